#include "rigid/hinge_joint.hpp"

namespace myofem::rigid {

Eigen::Isometry3d HingeJoint::transform(double angle) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(angle - rest_angle, axis).toRotationMatrix();
  t.translation() = hinge - t.linear() * hinge;
  return t;
}

Eigen::Vector3d HingeJoint::point(const Eigen::Vector3d& rest_point, double angle) const {
  return transform(angle) * rest_point;
}

Eigen::Vector3d HingeJoint::point_rate(const Eigen::Vector3d& rest_point, double angle) const {
  return axis.cross(point(rest_point, angle) - hinge);
}

Eigen::Vector3d HingeJoint::point_curvature(const Eigen::Vector3d& rest_point, double angle) const {
  return axis.cross(axis.cross(point(rest_point, angle) - hinge));
}

}  // namespace myofem::rigid
