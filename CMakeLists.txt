cmake_minimum_required(VERSION 3.22)
project(myofem VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the solvers are the product and debug builds are ~20x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MYOFEM_BUILD_TESTS "Build the GoogleTest suite" ON)
# tools/run_tests.sh --sanitize: every target (libraries, tests, the command)
# with AddressSanitizer and UndefinedBehaviorSanitizer; a report stops the
# process (no recovery), so a test that runs myofem sees it fail
option(MYOFEM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# tools/fuzz.sh: libFuzzer targets (tests/fuzz), clang only; every target is
# instrumented for coverage and built with ASan + UBSan
option(MYOFEM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
# seconds a test may take; a sanitized Debug build runs ~10x slower
set(MYOFEM_TEST_TIMEOUT 300 CACHE STRING "ctest TIMEOUT of each GoogleTest case, s")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunmatrixsparse sunlinsolklu
  sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
find_package(Cholmod REQUIRED)
find_package(Spectra REQUIRED)

# warning and optimisation flags live in interface targets linked PRIVATE
add_library(myofem_warnings INTERFACE)
target_compile_options(myofem_warnings INTERFACE -Wall -Wextra)
add_library(myofem::warnings ALIAS myofem_warnings)

if(MYOFEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MYOFEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MYOFEM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src/util)
add_subdirectory(src/fem)
add_subdirectory(src/muscle)
add_subdirectory(src/rigid)
add_subdirectory(src/contact)
add_subdirectory(src/solve)
add_subdirectory(src/scene)
add_subdirectory(src/model)
add_subdirectory(src/io)
add_subdirectory(src/embed)
add_subdirectory(src/cage)
add_subdirectory(src/render)
add_subdirectory(src/app)
add_subdirectory(tools)

if(MYOFEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MYOFEM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
