#pragma once
// Shared checks for the signed-distance tests: central differences of d and
// of its gradient, so every shape's normal and Hessian are checked against
// its own distance values rather than against the formulas that made them.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "contact/signed_distance.hpp"

namespace myofem::testing {

/// max |grad d - central difference of d| and max |H - central difference of grad d|.
struct DerivativeErrors {
  double gradient = 0.0;
  double hessian = 0.0;
};

inline DerivativeErrors derivative_errors(const contact::SignedDistance& field, const Eigen::Vector3d& x,
                                          double h = 1e-6) {
  const contact::DistanceSample s = field.evaluate(x);
  DerivativeErrors e;
  Eigen::Matrix3d fd_hessian;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d step = h * Eigen::Vector3d::Unit(k);
    const auto plus = field.evaluate(x + step), minus = field.evaluate(x - step);
    e.gradient = std::max(e.gradient, std::abs((plus.distance - minus.distance) / (2 * h) - s.normal[k]));
    fd_hessian.col(k) = (plus.normal - minus.normal) / (2 * h);
  }
  e.hessian = (fd_hessian - s.hessian).cwiseAbs().maxCoeff();
  return e;
}

/// Points in a box, reproducible.
inline std::vector<Eigen::Vector3d> sample_points(int count, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                                                  unsigned seed = 7) {
  std::srand(seed);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d r = 0.5 * (Eigen::Vector3d::Random() + Eigen::Vector3d::Ones());
    points.push_back(lower + r.cwiseProduct(upper - lower));
  }
  return points;
}

}  // namespace myofem::testing
