add_library(myofem_solve STATIC
  continuation_equilibrium.cpp
  compressed_pattern.cpp
  cvode_integrator.cpp
  jointed_muscle_system.cpp
  first_order_newton_matrix.cpp
  linear_static.cpp
  linearised_modes.cpp
  modal_analysis.cpp
  muscle_system.cpp
  newton_equilibrium.cpp
  quick_release.cpp
  rigid_motions.cpp
  shared_pattern_product.cpp
  singular_pivot.cpp
  sparse_cholesky.cpp
  spectrum_summary.cpp
  tension_length.cpp
  trajectory.cpp
  trajectory_sample.cpp
  sundials_handles.cpp
)
add_library(myofem::solve ALIAS myofem_solve)
target_link_libraries(myofem_solve
  PUBLIC myofem::fem myofem::muscle myofem::rigid myofem::contact myofem::util Eigen3::Eigen
  PRIVATE Cholmod::Cholmod Spectra::Spectra myofem::warnings
    SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
    SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu
    SUNDIALS::sunnonlinsolfixedpoint)
