#pragma once
/// @file capsule_distance.hpp
/// A solid capsule: all points within `radius` of the segment ab.
/// d = |x - q| - r with q the closest point of the segment, exact.

#include "contact/signed_distance.hpp"

namespace myofem::contact {

class CapsuleDistance final : public SignedDistance {
 public:
  /// @throws std::invalid_argument unless radius > 0 and |b - a| > 0
  CapsuleDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);
  DistanceSample evaluate(const Eigen::Vector3d& x) const override;
  std::string shape() const override { return "capsule"; }

 private:
  Eigen::Vector3d m_a, m_axis;  // unit axis from a to b
  double m_length, m_radius;
};

}  // namespace myofem::contact
