#include "muscle/cubic_spline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace myofem::muscle {

NaturalCubicSpline::NaturalCubicSpline(const std::vector<double>& x,
                                       const std::vector<double>& y)
    : m_x(x), m_y(y) {
  build();
}


NaturalCubicSpline::NaturalCubicSpline(const Eigen::Ref<const Eigen::VectorXd>& x,
                                       const Eigen::Ref<const Eigen::VectorXd>& y)
    : m_x(x.data(), x.data() + x.size()), m_y(y.data(), y.data() + y.size()) {
  build();
}


void NaturalCubicSpline::build() {
  // validate the knots: this is input, so the checks stay on in release builds
  if (m_x.size() != m_y.size()) {
    throw std::invalid_argument("NaturalCubicSpline: " + std::to_string(m_x.size()) +
                                " x knots but " + std::to_string(m_y.size()) + " y knots");
  }
  if (m_x.size() < 2) {
    throw std::invalid_argument("NaturalCubicSpline: needs at least 2 knots, got " +
                                std::to_string(m_x.size()));
  }
  const std::size_t num_knots = m_x.size();
  for (std::size_t i = 0; i < num_knots; ++i) {
    if (!std::isfinite(m_x[i]) || !std::isfinite(m_y[i])) {
      throw std::invalid_argument("NaturalCubicSpline: knot " + std::to_string(i) +
                                  " is not finite");
    }
    // written as !(a < b) so that equal knots are rejected too
    if (i > 0 && !(m_x[i - 1] < m_x[i])) {
      throw std::invalid_argument("NaturalCubicSpline: knots must be strictly increasing, but x[" +
                                  std::to_string(i - 1) + "] >= x[" + std::to_string(i) + "]");
    }
  }

  const std::size_t num_intervals = num_knots - 1;
  std::vector<double> h(num_intervals);
  std::vector<double> secant(num_intervals);
  for (std::size_t i = 0; i < num_intervals; ++i) {
    h[i] = m_x[i + 1] - m_x[i];  // > 0, checked above
    secant[i] = (m_y[i + 1] - m_y[i]) / h[i];
  }

  // second derivatives M at the knots; M_0 = M_{n-1} = 0 (natural ends).
  // interior rows: h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
  //                = 6 (secant_i - secant_{i-1}),
  // strictly diagonally dominant, so the Thomas algorithm needs no pivoting.
  std::vector<double> second(num_knots, 0.0);
  if (num_knots > 2) {
    const std::size_t num_interior = num_knots - 2;
    std::vector<double> upper(num_interior);  // modified super-diagonal
    std::vector<double> rhs(num_interior);    // modified right-hand side
    for (std::size_t k = 0; k < num_interior; ++k) {
      const std::size_t i = k + 1;
      const double lower = h[i - 1];
      const double diag = 2.0 * (h[i - 1] + h[i]);
      const double r = 6.0 * (secant[i] - secant[i - 1]);
      // the pivot is >= h_{i-1} + 2 h_i > 0 by diagonal dominance
      const double pivot = k == 0 ? diag : diag - lower * upper[k - 1];
      upper[k] = h[i] / pivot;
      rhs[k] = (k == 0 ? r : r - lower * rhs[k - 1]) / pivot;
    }
    for (std::size_t k = num_interior; k-- > 0;) {
      second[k + 1] = rhs[k] - (k + 1 < num_interior ? upper[k] * second[k + 2] : 0.0);
    }
  }

  // per-interval polynomial coefficients in t = x - x_i
  m_b.resize(num_intervals);
  m_c.resize(num_intervals);
  m_d.resize(num_intervals);
  for (std::size_t i = 0; i < num_intervals; ++i) {
    m_b[i] = secant[i] - h[i] * (2.0 * second[i] + second[i + 1]) / 6.0;
    m_c[i] = 0.5 * second[i];
    m_d[i] = (second[i + 1] - second[i]) / (6.0 * h[i]);
  }
  const std::size_t last = num_intervals - 1;
  m_slope_left = m_b[0];
  m_slope_right = m_b[last] + h[last] * (2.0 * m_c[last] + 3.0 * h[last] * m_d[last]);
}


std::size_t NaturalCubicSpline::interval(double x) const {
  // first knot strictly greater than x, minus one; clamped so that a NaN
  // query still lands on a valid interval (and propagates as NaN)
  const auto above = static_cast<std::size_t>(
      std::upper_bound(m_x.begin(), m_x.end(), x) - m_x.begin());
  return std::clamp<std::size_t>(above, 1, m_x.size() - 1) - 1;
}


double NaturalCubicSpline::value(double x) const {
  if (x < m_x.front()) return m_y.front() + m_slope_left * (x - m_x.front());
  if (x >= m_x.back()) return m_y.back() + m_slope_right * (x - m_x.back());
  const std::size_t i = interval(x);
  const double t = x - m_x[i];
  return m_y[i] + t * (m_b[i] + t * (m_c[i] + t * m_d[i]));
}


double NaturalCubicSpline::derivative(double x) const {
  if (x < m_x.front()) return m_slope_left;
  if (x >= m_x.back()) return m_slope_right;
  const std::size_t i = interval(x);
  const double t = x - m_x[i];
  return m_b[i] + t * (2.0 * m_c[i] + 3.0 * t * m_d[i]);
}


double NaturalCubicSpline::second_derivative(double x) const {
  if (x < m_x.front() || x >= m_x.back()) return 0.0;
  const std::size_t i = interval(x);
  const double t = x - m_x[i];
  return 2.0 * m_c[i] + 6.0 * t * m_d[i];
}

}  // namespace myofem::muscle
