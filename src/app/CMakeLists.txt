add_executable(myofem main.cpp commands.cpp)
target_link_libraries(myofem PRIVATE myofem::scene myofem::solve myofem::fem myofem::util
  CLI11::CLI11 myofem::warnings)
# the plotting script lives in the source tree
target_compile_definitions(myofem PRIVATE MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
