# rigid colliders: signed distances (analytic and meshes) and the penalty contact;
# contact between deforming bodies (muscles) on their deformed boundaries
add_library(myofem_contact STATIC
  blended_penalty.cpp
  capsule_distance.cpp
  closest_point_on_triangle.cpp
  contact_set.cpp
  deformed_boundary.cpp
  ellipsoid_distance.cpp
  mesh_distance.cpp
  muscle_contact.cpp
  penalty_law.cpp
  placement.cpp
  plane_distance.cpp
  point_distance.cpp
  point_triangle_distance.cpp
  pseudo_normals.cpp
  separation_bounds.cpp
  sphere_distance.cpp
  triangle_bvh.cpp
)
add_library(myofem::contact ALIAS myofem_contact)
target_link_libraries(myofem_contact PUBLIC myofem::fem Eigen3::Eigen PRIVATE myofem::warnings)
