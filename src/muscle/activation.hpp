#pragma once
/// @file activation.hpp
/// Muscle activation a(t) in [0, 1]: a piecewise-linear schedule from the
/// scene, optionally filtered by first-order excitation-activation dynamics
/// (the paper neglects them; off by default).

#include <vector>

namespace myofem::muscle {

/// A piecewise-linear function of time through (time, value) knots, constant
/// before the first and after the last knot.
class PiecewiseLinear {
 public:
  PiecewiseLinear() = default;
  /// @param[in] times strictly increasing, s
  /// @param[in] values one per time
  PiecewiseLinear(std::vector<double> times, std::vector<double> values);
  static PiecewiseLinear constant(double value) { return PiecewiseLinear({0.0}, {value}); }
  double operator()(double time) const;
  /// d/dt: the slope of the piece time lies in, the earlier one at a knot (an
  /// integration that stops at a knot sees the piece it integrated), 0
  /// outside the knots.
  double slope(double time) const;
  /// Knot times, where the slope may jump (integrators restart there).
  const std::vector<double>& times() const { return m_times; }

 private:
  std::vector<double> m_times{0.0};
  std::vector<double> m_values{0.0};
};

/// First-order activation dynamics da/dt = (u - a) / tau, with
/// tau = activation_time while u > a and deactivation_time otherwise
/// (Zajac 1989; Thelen 2003 uses 0.01 s and 0.04 s).
struct ActivationDynamics {
  double activation_time = 0.01;    ///< s
  double deactivation_time = 0.04;  ///< s
};

/// a(t). With dynamics, the excitation schedule u(t) is integrated once, at
/// construction, on a fine grid (the activation depends on time only, so it
/// need not be part of the mechanical state).
class Activation {
 public:
  /// Activation equal to the schedule.
  explicit Activation(PiecewiseLinear schedule);
  /// Activation filtered from the excitation `schedule` over [0, end_time].
  Activation(PiecewiseLinear excitation, const ActivationDynamics& dynamics, double end_time);
  double operator()(double time) const;
  /// Times where a(t) has a kink.
  const std::vector<double>& kinks() const { return m_kinks; }

 private:
  PiecewiseLinear m_curve;
  std::vector<double> m_kinks;
};

}  // namespace myofem::muscle
