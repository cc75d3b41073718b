add_library(myofem_scene STATIC
  dynamics.cpp
  frame_clip.cpp
  model.cpp
  model_memory.cpp
  rigid_restraints.cpp
  scene_fingerprint.cpp
  scene.cpp
  static_equilibrium.cpp
  table_reader.cpp
)
add_library(myofem::scene ALIAS myofem_scene)
target_link_libraries(myofem_scene
  PUBLIC myofem::solve myofem::contact myofem::embed myofem::muscle myofem::fem myofem::util tomlplusplus::tomlplusplus Eigen3::Eigen
  PRIVATE myofem::warnings)
