#include "contact/placement.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace myofem::contact {

Eigen::Matrix3d axis_angle_rotation(const Eigen::Vector3d& axis, double degrees) {
  const double length = axis.norm();
  if (!(length > 1e-12)) throw std::invalid_argument("axis_angle_rotation: the axis must not be zero");
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis / length).toRotationMatrix();
}

}  // namespace myofem::contact
