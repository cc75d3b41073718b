# the commands live in a library so tests can drive them; main is only the CLI
add_library(myofem_app STATIC
  cache_match.cpp
  cage_command.cpp
  camera_framing.cpp
  camera_path.cpp
  experiment_commands.cpp
  experiment_plot.cpp
  export_command.cpp
  frame_assembly.cpp
  huge_page_relaunch.cpp
  info_command.cpp
  modes_command.cpp
  movie_look.cpp
  overlay_content.cpp
  muscles_commands.cpp
  muscles_csv.cpp
  prepare_model.cpp
  reduction_stats.cpp
  render_command.cpp
  simulate_command.cpp
  simulation_thread.cpp
  static_command.cpp
  surface_fields.cpp
)
target_include_directories(myofem_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(myofem_app
  PUBLIC myofem::cage myofem::io myofem::model myofem::scene myofem::solve myofem::fem myofem::embed myofem::render myofem::util
  PRIVATE myofem::warnings)
# the plotting script and the shaders live in the source tree
target_compile_definitions(myofem_app PRIVATE MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(myofem main.cpp)
target_link_libraries(myofem PRIVATE myofem_app CLI11::CLI11 myofem::warnings)
