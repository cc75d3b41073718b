#pragma once
/// @file placement.hpp
/// Where a collider stands: a rotation (axis-angle, as scenes write it) about
/// the shape's own centre, then a translation.

#include <Eigen/Core>

namespace myofem::contact {

struct Placement {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< cm

  /// x -> pivot + R (x - pivot) + t: rotates about `pivot`, then moves.
  Eigen::Vector3d apply(const Eigen::Vector3d& x, const Eigen::Vector3d& pivot) const {
    return pivot + rotation * (x - pivot) + translation;
  }
};

/// Rotation by `degrees` about `axis` (need not be unit; must not be zero).
/// @throws std::invalid_argument for a zero axis
Eigen::Matrix3d axis_angle_rotation(const Eigen::Vector3d& axis, double degrees);

}  // namespace myofem::contact
