add_library(myofem_muscle STATIC
  activation.cpp
  cubic_spline.cpp
  fiber_bundle.cpp
  nodal_fiber_field.cpp
  series_chains.cpp
  tendon.cpp
  tendon_segment.cpp
  zajac_curves.cpp
)
add_library(myofem::muscle ALIAS myofem_muscle)
target_link_libraries(myofem_muscle PUBLIC myofem::fem myofem::util Eigen3::Eigen PRIVATE myofem::warnings)
