add_library(myofem_solve STATIC
  block_diagonal_pattern.cpp
  cholmod_huge_pages.cpp
  continuation_equilibrium.cpp
  compressed_pattern.cpp
  custom_linear_solver.cpp
  cvode_failure.cpp
  cvode_integrator.cpp
  cvode_options.cpp
  vector_kernels.cpp
  integrator_stats.cpp
  step_orders.cpp
  klu_linear_solver.cpp
  reduced_linear_solver.cpp
  reduced_newton_solver.cpp
  dense_first_order_jacobian.cpp
  first_order_newton_matrix.cpp
  growing_projection.cpp
  linear_static.cpp
  linearised_modes.cpp
  linearised_stiffness.cpp
  m_orthonormal.cpp
  nonnegative_least_squares.cpp
  modal_analysis.cpp
  modal_derivatives.cpp
  snapshot_pod.cpp
  newton_equilibrium.cpp
  rigid_motions.cpp
  projected_system.cpp
  reduced_basis.cpp
  reduced_cubature.cpp
  shared_pattern_product.cpp
  singular_pivot.cpp
  sparse_cholesky.cpp
  spectrum_summary.cpp
  subspace_equilibrium.cpp
  trajectory.cpp
  sundials_handles.cpp
  symmetric_part.cpp
)
add_library(myofem::solve ALIAS myofem_solve)
target_link_libraries(myofem_solve
  PUBLIC myofem::fem myofem::util Eigen3::Eigen
  PRIVATE Cholmod::Cholmod Spectra::Spectra myofem::warnings
    SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
    SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu
    SUNDIALS::sunnonlinsolfixedpoint)
