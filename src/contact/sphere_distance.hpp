#pragma once
/// @file sphere_distance.hpp
/// A solid sphere: d = |x - c| - r, exact.

#include "contact/signed_distance.hpp"

namespace myofem::contact {

class SphereDistance final : public SignedDistance {
 public:
  /// @throws std::invalid_argument unless radius > 0
  SphereDistance(const Eigen::Vector3d& centre, double radius);
  DistanceSample evaluate(const Eigen::Vector3d& x) const override;
  std::string shape() const override { return "sphere"; }

 private:
  Eigen::Vector3d m_centre;
  double m_radius;
};

}  // namespace myofem::contact
