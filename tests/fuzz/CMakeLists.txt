# libFuzzer targets (tools/fuzz.sh TARGET SECONDS builds and runs one). Each
# takes the fuzzer's bytes as one input file of its kind and checks that the
# reader either returns a valid result or throws InputError (exit 2's clear
# line); anything else (another exception, a crash, a sanitizer report, more
# than a second) is a finding.
function(myofem_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} myofem::warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE MYOFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

myofem_add_fuzz_target(fuzz_inp_reader LIBS myofem::fem)
myofem_add_fuzz_target(fuzz_scene LIBS myofem::model myofem::scene)
myofem_add_fuzz_target(fuzz_trajectory_cache LIBS myofem::io)
myofem_add_fuzz_target(fuzz_surface LIBS myofem::embed myofem::fem)
myofem_add_fuzz_target(fuzz_cage LIBS myofem::cage myofem::embed myofem::fem)
