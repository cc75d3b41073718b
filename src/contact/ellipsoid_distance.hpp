#pragma once
/// @file ellipsoid_distance.hpp
/// A solid ellipsoid with semi-axes (a, b, c) along the columns of a
/// rotation, about a centre. The true Euclidean signed distance: the closest
/// surface point p(t)_i = e_i^2 y_i / (e_i^2 + t) in the ellipsoid's frame,
/// with the Lagrange parameter t the largest root of
///   F(t) = sum_i (e_i y_i / (e_i^2 + t))^2 - 1,
/// found by Newton's method safeguarded by bisection (F is convex and
/// decreasing on the bracket, so Newton from the left converges monotonically).
/// Points on a plane through the smallest axis are handled separately
/// (there the closest point may leave that plane).

#include <Eigen/Core>

#include "contact/signed_distance.hpp"

namespace myofem::contact {

/// The closest point of the ellipsoid surface sum (p_i / e_i)^2 = 1 to y,
/// both in the ellipsoid's own frame (centred, axis-aligned).
/// @param[in] radii e, all > 0; @param[in] y the point
/// @param[out] lagrange t at the solution (y - p = t D p, D = diag(1/e^2)),
///   may be null
Eigen::Vector3d ellipsoid_closest_point(const Eigen::Vector3d& radii, const Eigen::Vector3d& y,
                                        double* lagrange = nullptr);

class EllipsoidDistance final : public SignedDistance {
 public:
  /// @param[in] rotation its columns are the directions of the three radii
  /// @throws std::invalid_argument unless every radius is > 0
  EllipsoidDistance(const Eigen::Vector3d& centre, const Eigen::Vector3d& radii,
                    const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity());
  DistanceSample evaluate(const Eigen::Vector3d& x) const override;
  std::string shape() const override { return "ellipsoid"; }

 private:
  Eigen::Vector3d m_centre, m_radii;
  Eigen::Matrix3d m_rotation;
};

}  // namespace myofem::contact
