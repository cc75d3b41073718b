#include "contact/point_distance.hpp"

namespace myofem::contact {

DistanceSample ball_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& centre, double radius,
                             const Eigen::Vector3d& axis, const Eigen::Vector3d& fallback_normal) {
  DistanceSample s;
  const Eigen::Vector3d offset = x - centre;
  const double r = offset.norm();
  s.distance = r - radius;
  // on the core itself the normal is undefined: any direction is as close
  if (!(r > 1e-12)) {
    s.normal = fallback_normal;
    return s;
  }
  s.normal = offset / r;
  s.hessian = (Eigen::Matrix3d::Identity() - s.normal * s.normal.transpose() - axis * axis.transpose()) / r;
  return s;
}

}  // namespace myofem::contact
