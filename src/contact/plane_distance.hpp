#pragma once
/// @file plane_distance.hpp
/// A half-space: everything behind the plane through `point` with outward
/// `normal` is solid. d = n . (x - p), exact, Hessian zero.

#include "contact/signed_distance.hpp"

namespace myofem::contact {

class PlaneDistance final : public SignedDistance {
 public:
  /// @throws std::invalid_argument for a zero normal
  PlaneDistance(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  DistanceSample evaluate(const Eigen::Vector3d& x) const override;
  std::string shape() const override { return "plane"; }

 private:
  Eigen::Vector3d m_point, m_normal;
};

}  // namespace myofem::contact
