# a scene's TOML file read into typed settings, and nothing else
add_library(myofem_scene STATIC
  cage_mesh_table.cpp
  mesh_sets.cpp
  movie_keys.cpp
  muscle_scene.cpp
  read_collider.cpp
  read_joint.cpp
  read_loads.cpp
  read_material.cpp
  read_mesh.cpp
  read_muscle.cpp
  read_muscles.cpp
  read_reduction.cpp
  read_simulation.cpp
  read_surface.cpp
  read_tendon.cpp
  read_view.cpp
  scene.cpp
  scene_fingerprint.cpp
  table_reader.cpp
)
add_library(myofem::scene ALIAS myofem_scene)
target_link_libraries(myofem_scene
  PUBLIC myofem::cage myofem::contact myofem::embed myofem::muscle myofem::fem myofem::util tomlplusplus::tomlplusplus Eigen3::Eigen
  PRIVATE myofem::warnings)
