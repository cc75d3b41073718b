add_library(myofem_solve STATIC
  linear_static.cpp
  modal_analysis.cpp
  sparse_cholesky.cpp
)
add_library(myofem::solve ALIAS myofem_solve)
target_link_libraries(myofem_solve
  PUBLIC myofem::fem myofem::util Eigen3::Eigen
  PRIVATE Cholmod::Cholmod Spectra::Spectra myofem::warnings)
