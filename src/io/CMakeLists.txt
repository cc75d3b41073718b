# files other programs (or later myofem runs) read: the trajectory cache and the exports
add_library(myofem_io STATIC
  trajectory_cache.cpp
)
add_library(myofem::io ALIAS myofem_io)
target_link_libraries(myofem_io
  PUBLIC myofem::solve myofem::util Eigen3::Eigen
  PRIVATE myofem::warnings)
