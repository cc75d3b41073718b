#pragma once
/// @file polynomial_fit.hpp
/// Weighted least-squares polynomials of one variable, the smoothing of the
/// centreline's section centroids and of the twist angle along it. The
/// variable is mapped to [-1, 1] over the samples' range and the basis is
/// Legendre's, so the normal equations stay well conditioned.

#include <Eigen/Core>

#include <vector>

namespace myofem::cage {

class PolynomialFit {
 public:
  PolynomialFit() = default;
  /// Fits values (#samples x #columns, one polynomial per column) at `x`
  /// with weights >= 0, of degree min(max_degree, #samples with weight - 1);
  /// with no weighted sample the fit is zero.
  PolynomialFit(const std::vector<double>& x, const Eigen::MatrixXd& values, const std::vector<double>& weights,
                int max_degree);
  /// The fitted values at x (a row of #columns); outside the samples' range
  /// the polynomial extrapolates.
  Eigen::RowVectorXd operator()(double x) const;
  int degree() const { return static_cast<int>(m_coefficients.rows()) - 1; }

 private:
  double m_centre = 0.0, m_half_width = 1.0;
  Eigen::MatrixXd m_coefficients;  ///< (degree + 1) x #columns, Legendre coefficients
};

}  // namespace myofem::cage
