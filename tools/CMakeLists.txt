# Benchmarks: built on request (make myofem_bench_frame myofem_bench_cholesky
# myofem_bench_muscle_contact),
# never run by ctest.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(myofem_bench_frame EXCLUDE_FROM_ALL bench_frame.cpp)
  target_link_libraries(myofem_bench_frame PRIVATE myofem_app benchmark::benchmark myofem::warnings)
  target_compile_definitions(myofem_bench_frame PRIVATE MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(myofem_bench_cholesky EXCLUDE_FROM_ALL bench_cholesky.cpp)
  target_link_libraries(myofem_bench_cholesky PRIVATE myofem::solve myofem::fem benchmark::benchmark myofem::warnings)
  add_executable(myofem_bench_muscle_contact EXCLUDE_FROM_ALL bench_muscle_contact.cpp)
  target_link_libraries(myofem_bench_muscle_contact PRIVATE myofem::contact myofem::embed myofem::fem
                        benchmark::benchmark myofem::warnings)
  target_compile_definitions(myofem_bench_muscle_contact PRIVATE MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
