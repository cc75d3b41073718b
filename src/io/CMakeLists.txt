# files other programs (or later myofem runs) read: the trajectory cache and the exports
add_library(myofem_io STATIC
  obj_writer.cpp
  point_cache.cpp
  trajectory_cache.cpp
  vtk_series.cpp
)
add_library(myofem::io ALIAS myofem_io)
target_link_libraries(myofem_io
  PUBLIC myofem::model myofem::fem myofem::util Eigen3::Eigen
  PRIVATE myofem::warnings)
