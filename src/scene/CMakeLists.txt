add_library(myofem_scene STATIC
  cage_mesh_table.cpp
  dynamics.cpp
  frame_clip.cpp
  model.cpp
  scene_fingerprint.cpp
  scene.cpp
  static_equilibrium.cpp
  table_reader.cpp
)
add_library(myofem::scene ALIAS myofem_scene)
target_link_libraries(myofem_scene
  PUBLIC myofem::cage myofem::solve myofem::contact myofem::embed myofem::muscle myofem::fem myofem::util tomlplusplus::tomlplusplus Eigen3::Eigen
  PRIVATE myofem::warnings)
