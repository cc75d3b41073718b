add_library(myofem_rigid STATIC
  hinge_joint.cpp
  hinge_inverse_kinematics.cpp
  hinged_body.cpp
)
add_library(myofem::rigid ALIAS myofem_rigid)
target_include_directories(myofem_rigid PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(myofem_rigid PUBLIC Eigen3::Eigen PRIVATE myofem::warnings)
