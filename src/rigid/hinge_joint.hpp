#pragma once
/// @file hinge_joint.hpp
/// A hinge (revolute joint, e.g. the elbow): a rigid body turns about a fixed
/// world axis through a fixed point. Its geometry (points on the body) is
/// given at the rest angle; at angle theta the body is rotated by
/// theta - rest_angle about the axis (right-hand rule: positive is flexion
/// when the axis is chosen so).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace myofem::rigid {

struct HingeJoint {
  Eigen::Vector3d hinge = Eigen::Vector3d::Zero();  ///< a point on the axis, cm
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit vector
  double rest_angle = 0.0;                          ///< angle of the given geometry, rad
  double min_angle = -M_PI;                         ///< joint limits, rad
  double max_angle = M_PI;

  /// The body's rigid transform at `angle` (rad): world point of a body point given at rest.
  Eigen::Isometry3d transform(double angle) const;
  /// Where the body point `rest_point` (cm, given at the rest angle) is at `angle`.
  Eigen::Vector3d point(const Eigen::Vector3d& rest_point, double angle) const;
  /// d point / d angle = axis x (point - hinge), cm/rad.
  Eigen::Vector3d point_rate(const Eigen::Vector3d& rest_point, double angle) const;
  /// d^2 point / d angle^2 = axis x (axis x (point - hinge)), cm/rad^2.
  Eigen::Vector3d point_curvature(const Eigen::Vector3d& rest_point, double angle) const;
};

}  // namespace myofem::rigid
