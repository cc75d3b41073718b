add_executable(myofem main.cpp commands.cpp)
target_link_libraries(myofem PRIVATE myofem::scene myofem::solve myofem::fem myofem::util
  CLI11::CLI11 myofem::warnings)
