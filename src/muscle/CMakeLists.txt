add_library(myofem_muscle STATIC cubic_spline.cpp zajac_curves.cpp)
add_library(myofem::muscle ALIAS myofem_muscle)
target_link_libraries(myofem_muscle PUBLIC myofem::util Eigen3::Eigen PRIVATE myofem::warnings)
