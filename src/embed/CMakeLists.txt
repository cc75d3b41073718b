find_package(assimp REQUIRED)

add_library(myofem_embed STATIC
  element_tree.cpp
  fiber_tangents.cpp
  point_location.cpp
  surface_embedding.cpp
  surface_mesh.cpp
  vertex_normals.cpp
)
add_library(myofem::embed ALIAS myofem_embed)
target_link_libraries(myofem_embed
  PUBLIC myofem::fem myofem::util Eigen3::Eigen
  PRIVATE assimp::assimp myofem::warnings)
