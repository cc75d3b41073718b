add_library(myofem_scene STATIC
  correction_loads.cpp
  dynamics.cpp
  frame_clip.cpp
  model.cpp
  reduced_model.cpp
  reduction_settings.cpp
  scene_fingerprint.cpp
  scene.cpp
  static_equilibrium.cpp
  table_reader.cpp
)
add_library(myofem::scene ALIAS myofem_scene)
target_link_libraries(myofem_scene
  PUBLIC myofem::solve myofem::contact myofem::embed myofem::muscle myofem::fem myofem::util tomlplusplus::tomlplusplus Eigen3::Eigen
  PRIVATE myofem::warnings)
