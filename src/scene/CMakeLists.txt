# a scene's TOML file read into typed settings, and nothing else
add_library(myofem_scene STATIC
  scene_fingerprint.cpp
  scene.cpp
  table_reader.cpp
)
add_library(myofem::scene ALIAS myofem_scene)
target_link_libraries(myofem_scene
  PUBLIC myofem::contact myofem::embed myofem::muscle myofem::fem myofem::util tomlplusplus::tomlplusplus Eigen3::Eigen
  PRIVATE myofem::warnings)
