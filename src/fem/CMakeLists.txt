add_library(myofem_fem STATIC
  boundary_faces.cpp
  box_mesh.cpp
  dof_map.cpp
  elastic_body.cpp
  element_geometry.cpp
  element_matrices.cpp
  hex20.cpp
  hyperelastic.cpp
  inp_reader.cpp
  inp_syntax.cpp
  linear_elastic.cpp
  mesh.cpp
  nodal_stress.cpp
  nonlinear_elasticity.cpp
  nonlinear_element.cpp
  quadrature.cpp
  sparse_assembler.cpp
)
add_library(myofem::fem ALIAS myofem_fem)
target_link_libraries(myofem_fem PUBLIC myofem::util Eigen3::Eigen PRIVATE myofem::warnings)
