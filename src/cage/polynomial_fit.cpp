#include "cage/polynomial_fit.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace myofem::cage {

namespace {

/// P_0 .. P_degree at t.
Eigen::RowVectorXd legendre(double t, int degree) {
  Eigen::RowVectorXd p(degree + 1);
  p[0] = 1.0;
  if (degree >= 1) p[1] = t;
  for (int n = 1; n < degree; ++n) p[n + 1] = ((2 * n + 1) * t * p[n] - n * p[n - 1]) / (n + 1);
  return p;
}

}  // namespace

PolynomialFit::PolynomialFit(const std::vector<double>& x, const Eigen::MatrixXd& values,
                             const std::vector<double>& weights, int max_degree) {
  int num_weighted = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (weights[i] > 0.0) {
      ++num_weighted;
      lo = std::min(lo, x[i]);
      hi = std::max(hi, x[i]);
    }
  if (num_weighted == 0) {
    m_coefficients = Eigen::MatrixXd::Zero(1, values.cols());
    return;
  }
  m_centre = 0.5 * (lo + hi);
  m_half_width = hi > lo ? 0.5 * (hi - lo) : 1.0;
  const int degree = std::max(0, std::min(max_degree, num_weighted - 1));
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(num_weighted, degree + 1);
  Eigen::MatrixXd rhs(num_weighted, values.cols());
  int row = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(weights[i] > 0.0)) continue;
    const double w = std::sqrt(weights[i]);
    basis.row(row) = w * legendre((x[i] - m_centre) / m_half_width, degree);
    rhs.row(row) = w * values.row(static_cast<Eigen::Index>(i));
    ++row;
  }
  m_coefficients = basis.colPivHouseholderQr().solve(rhs);
}

Eigen::RowVectorXd PolynomialFit::operator()(double x) const {
  return legendre((x - m_centre) / m_half_width, degree()) * m_coefficients;
}

}  // namespace myofem::cage
