#include "muscle/activation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace myofem::muscle {

PiecewiseLinear::PiecewiseLinear(std::vector<double> times, std::vector<double> values)
    : m_times(std::move(times)), m_values(std::move(values)) {
  if (m_times.empty() || m_times.size() != m_values.size())
    throw std::invalid_argument("piecewise-linear schedule needs one value per time");
  for (std::size_t i = 1; i < m_times.size(); ++i)
    if (!(m_times[i] > m_times[i - 1])) throw std::invalid_argument("schedule times must increase");
}

double PiecewiseLinear::operator()(double time) const {
  if (time <= m_times.front()) return m_values.front();
  if (time >= m_times.back()) return m_values.back();
  const auto hi = std::upper_bound(m_times.begin(), m_times.end(), time) - m_times.begin();
  const auto lo = hi - 1;
  const double s = (time - m_times[lo]) / (m_times[hi] - m_times[lo]);
  return m_values[lo] + s * (m_values[hi] - m_values[lo]);
}

double PiecewiseLinear::slope(double time) const {
  if (time <= m_times.front() || time > m_times.back()) return 0.0;
  const auto hi = std::lower_bound(m_times.begin(), m_times.end(), time) - m_times.begin();
  const auto lo = hi - 1;
  return (m_values[hi] - m_values[lo]) / (m_times[hi] - m_times[lo]);
}

Activation::Activation(PiecewiseLinear schedule) : m_curve(std::move(schedule)), m_kinks(m_curve.times()) {}

Activation::Activation(PiecewiseLinear excitation, const ActivationDynamics& dynamics, double end_time)
    : m_kinks(excitation.times()) {
  // RK4 with steps of at most tau_min / 40 (error ~1e-7), restarted at every
  // excitation knot so that steps in the excitation fall on grid points
  const double tau_min = std::min(dynamics.activation_time, dynamics.deactivation_time);
  const double max_step = tau_min / 40.0;
  auto rate = [&](double t, double a) {
    const double u = excitation(t);
    return (u - a) / (u > a ? dynamics.activation_time : dynamics.deactivation_time);
  };
  std::vector<double> breaks{0.0};
  for (double knot : excitation.times())
    if (knot > 0.0 && knot < end_time) breaks.push_back(knot);
  breaks.push_back(std::max(end_time, max_step));

  std::vector<double> times{0.0}, values{excitation(0.0)};
  double a = values.front();
  for (std::size_t piece = 0; piece + 1 < breaks.size(); ++piece) {
    const double span = breaks[piece + 1] - breaks[piece];
    if (span <= 0.0) continue;
    const long count = std::max(1L, static_cast<long>(std::ceil(span / max_step)));
    const double step = span / static_cast<double>(count);
    // evaluate the excitation just inside the piece, so a jump at its start counts
    for (long i = 0; i < count; ++i) {
      const double t = breaks[piece] + i * step;
      const double inside = i == 0 ? std::min(t + 1e-12 * span, t + step) : t;
      const double k1 = rate(inside, a);
      const double k2 = rate(t + step / 2, a + step / 2 * k1);
      const double k3 = rate(t + step / 2, a + step / 2 * k2);
      const double k4 = rate(t + step, a + step * k3);
      a += step / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      times.push_back(t + step);
      values.push_back(a);
    }
  }
  m_curve = PiecewiseLinear(std::move(times), std::move(values));
}

double Activation::operator()(double time) const { return m_curve(time); }

}  // namespace myofem::muscle
