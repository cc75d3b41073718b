add_library(myofem_util STATIC atomic_file.cpp file_hash.cpp input_file.cpp machine_memory.cpp number_format.cpp profiler.cpp progress.cpp)
target_include_directories(myofem_util PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(myofem_util PRIVATE myofem::warnings)
add_library(myofem::util ALIAS myofem_util)
