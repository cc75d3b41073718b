#pragma once
/// @file sweep_frame.hpp
/// The frame that sweeps along a centreline and the tube coordinates it
/// defines: (s, a, b) is the point at arc length s, offset a along the
/// frame's first normal and b along its second,
///   X(s, a, b) = C(s) + a N1(s) + b N2(s).
/// The normals are a rotation-minimising frame (double reflection, Wang,
/// Juettler, Zheng and Liu 2008) turned by a twist angle phi(s), so a
/// muscle whose sections turn along it (a twisted, flattened tendon) keeps
/// its bricks aligned with them. (N1, N2, T) is right-handed.

#include <Eigen/Core>

#include <functional>

#include "cage/centreline.hpp"

namespace myofem::cage {

class SweepFrame {
 public:
  SweepFrame() = default;
  /// @param[in] centreline the curve (copied)
  /// @param[in] first_normal N1 at s = 0 before the twist: any vector not
  ///   along the start tangent (its part normal to it is taken)
  /// @param[in] twist phi(s), rad, the frame's turn about T from the
  ///   rotation-minimising one; empty = none
  SweepFrame(Centreline centreline, const Eigen::Vector3d& first_normal,
             const std::function<double(double)>& twist = {});

  const Centreline& centreline() const { return m_centreline; }
  /// The same centreline and rotation-minimising frame with another twist.
  SweepFrame twisted(const std::function<double(double)>& twist) const;
  /// The same frame moved by `offset` (cm): the normals, arc lengths and twist unchanged.
  SweepFrame translated(const Eigen::Vector3d& offset) const;

  /// The twist at s, rad (0 without one).
  double twist(double s) const { return m_twist ? m_twist(s) : 0.0; }
  /// The rotation-minimising normals at s, before the twist.
  void untwisted_normals(double s, Eigen::Vector3d& r1, Eigen::Vector3d& r2) const;
  /// The unit normals at arc length s (constant on the end rays):
  /// N1 = cos(phi) R1 + sin(phi) R2, N2 = T x N1.
  void normals(double s, Eigen::Vector3d& n1, Eigen::Vector3d& n2) const;

  /// Tube coordinates (s, a, b) of a world point, cm.
  Eigen::Vector3d to_tube(const Eigen::Vector3d& point) const;
  /// The world point at tube coordinates (s, a, b), cm.
  Eigen::Vector3d to_world(const Eigen::Vector3d& tube) const;

 private:
  Centreline m_centreline;
  Eigen::Matrix<double, Eigen::Dynamic, 3> m_rmf;  ///< #points rotation-minimising N1
  std::function<double(double)> m_twist;           ///< phi(s), rad; empty = none
};

}  // namespace myofem::cage
