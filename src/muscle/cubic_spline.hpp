#pragma once
/// @file cubic_spline.hpp
/// A natural cubic spline through (x_i, y_i) knots: C2, piecewise cubic, with
/// zero second derivative at both end knots. Used for the tabulated Delp/SIMM
/// muscle curves, which SIMM itself evaluates as natural cubic splines.

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace myofem::muscle {

/// Natural cubic spline s(x) through n >= 2 knots with strictly increasing x.
///
/// On knot interval i, with t = x - x_i,
/// \f$ s(x) = a_i + b_i t + c_i t^2 + d_i t^3 \f$ and \f$ s''(x_0) = s''(x_{n-1}) = 0 \f$.
///
/// Outside [x_0, x_{n-1}] the spline is **extrapolated linearly** with the end
/// slope. Because the end second derivative of a natural spline is zero, this
/// extension is still C2. Callers that need another behaviour outside the knot
/// range (zero, clamping) apply it themselves.
///
/// Evaluation allocates nothing (a binary search over the knots), so a spline
/// built once can be evaluated in hot loops and from several threads.
class NaturalCubicSpline {
 public:
  /// Build the spline.
  /// @param[in] x knot abscissae, n >= 2, strictly increasing, finite
  /// @param[in] y knot values, same length as x, finite
  /// @throws std::invalid_argument if the sizes differ, n < 2, a value is not
  ///         finite, or x is not strictly increasing
  NaturalCubicSpline(const std::vector<double>& x, const std::vector<double>& y);

  /// Same as the std::vector constructor, for Eigen vectors (n x 1).
  NaturalCubicSpline(const Eigen::Ref<const Eigen::VectorXd>& x,
                     const Eigen::Ref<const Eigen::VectorXd>& y);

  /// s(x); linear extrapolation outside the knot range.
  double value(double x) const;
  /// s'(x); the end slope outside the knot range.
  double derivative(double x) const;
  /// s''(x); zero at the end knots and outside the knot range.
  double second_derivative(double x) const;

  /// Number of knots n.
  int num_knots() const { return static_cast<int>(m_x.size()); }
  /// First knot abscissa x_0.
  double x_min() const { return m_x.front(); }
  /// Last knot abscissa x_{n-1}.
  double x_max() const { return m_x.back(); }
  /// The knot abscissae, n.
  const std::vector<double>& knots_x() const { return m_x; }
  /// The knot values, n.
  const std::vector<double>& knots_y() const { return m_y; }

 private:
  void build();
  /// Index i of the interval [x_i, x_{i+1}] that holds x, for x_0 <= x < x_{n-1}.
  std::size_t interval(double x) const;

  std::vector<double> m_x;
  std::vector<double> m_y;
  // per-interval coefficients (n - 1 each) of a + b t + c t^2 + d t^3
  std::vector<double> m_b;
  std::vector<double> m_c;
  std::vector<double> m_d;
  // slopes at the two ends, used for the linear extrapolation
  double m_slope_left = 0.0;
  double m_slope_right = 0.0;
};

}  // namespace myofem::muscle
