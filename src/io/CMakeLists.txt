# what myofem writes for people and other programs: the commands' CSV, JSON
# and log tables, CVODE's counters, the trajectory cache and the exports
add_library(myofem_io STATIC
  csv_table.cpp
  experiment_output.cpp
  integrator_stats_line.cpp
  json_value.cpp
  model_summary_json.cpp
  modes_output.cpp
  obj_writer.cpp
  point_cache.cpp
  simulation_output.cpp
  static_output.cpp
  trajectory_cache.cpp
  vtk_series.cpp
)
add_library(myofem::io ALIAS myofem_io)
target_link_libraries(myofem_io
  PUBLIC myofem::model myofem::solve myofem::fem myofem::util Eigen3::Eigen
  PRIVATE myofem::warnings)
