#pragma once
/// @file signed_distance.hpp
/// A rigid collider's signed distance field: d(x) > 0 outside, < 0 inside,
/// with its gradient (the outward unit normal at the closest surface point)
/// and its Hessian (the change of that normal with x), which the contact
/// Jacobian needs. Implementations are true Euclidean distances, hence
/// 1-Lipschitz: |d(x) - d(y)| <= |x - y|, which the contact broad phase uses.

#include <Eigen/Core>

#include <string>

namespace myofem::contact {

/// d, grad d and the Hessian of d at one point.
struct DistanceSample {
  double distance = 0.0;                                  ///< cm, > 0 outside
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();      ///< grad d, unit
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();      ///< d grad d / dx, 1/cm, symmetric
};

class SignedDistance {
 public:
  virtual ~SignedDistance() = default;
  /// @param[in] x world point, cm
  virtual DistanceSample evaluate(const Eigen::Vector3d& x) const = 0;
  /// "plane", "sphere", ... for messages and `myofem info`.
  virtual std::string shape() const = 0;
};

}  // namespace myofem::contact
