# Benchmarks: built on request (make myofem_bench_frame myofem_bench_cholesky myofem_bench_cage
# myofem_bench_muscle_contact myofem_bench_arm_muscles),
# never run by ctest.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(myofem_bench_frame EXCLUDE_FROM_ALL bench_frame.cpp)
  target_link_libraries(myofem_bench_frame PRIVATE myofem_app benchmark::benchmark myofem::warnings)
  target_compile_definitions(myofem_bench_frame PRIVATE MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(myofem_bench_cholesky EXCLUDE_FROM_ALL bench_cholesky.cpp)
  target_link_libraries(myofem_bench_cholesky PRIVATE myofem::solve myofem::fem benchmark::benchmark myofem::warnings)
  add_executable(myofem_bench_muscle_contact EXCLUDE_FROM_ALL bench_muscle_contact.cpp)
  target_link_libraries(myofem_bench_muscle_contact PRIVATE myofem::model myofem::scene myofem::contact myofem::fem
                        benchmark::benchmark myofem::warnings)
  target_compile_definitions(myofem_bench_muscle_contact PRIVATE MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(myofem_bench_arm_muscles EXCLUDE_FROM_ALL bench_arm_muscles.cpp)
  target_link_libraries(myofem_bench_arm_muscles PRIVATE myofem::model myofem::scene benchmark::benchmark myofem::warnings)
  target_compile_definitions(myofem_bench_arm_muscles PRIVATE MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  find_package(assimp REQUIRED)
  add_executable(myofem_bench_cage EXCLUDE_FROM_ALL bench_cage.cpp)
  target_link_libraries(myofem_bench_cage PRIVATE myofem::cage assimp::assimp benchmark::benchmark myofem::warnings)
  # the procedural muscle is tests/cage/test_surfaces.hpp's
  target_include_directories(myofem_bench_cage PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(myofem_bench_cage PRIVATE MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# the reduced-dynamics speed targets, in-process (issue #17): make myofem_bench_reduced
add_executable(myofem_bench_reduced EXCLUDE_FROM_ALL bench_reduced.cpp)
target_link_libraries(myofem_bench_reduced PRIVATE myofem::model myofem::warnings)
target_compile_definitions(myofem_bench_reduced PRIVATE MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
