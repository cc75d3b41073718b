#include "muscle/zajac_curves.hpp"

#include "muscle/cubic_spline.hpp"

#include <array>
#include <cmath>
#include <vector>

namespace myofem::muscle {
namespace {

constexpr double pi = 3.14159265358979323846;

// the constants below must keep every denominator away from zero
static_assert(force_velocity_shortening_rate > 0.0, "atan(k) must be positive");
static_assert(force_velocity_eccentric_plateau > 1.0, "F_ecc - 1 must be positive");
static_assert(tendon_toe_strain > 0.0, "the toe region must not be empty");
static_assert(tendon_knee_strain > 0.0 && tendon_knee_strain < tendon_toe_strain,
              "the rounded knee must lie inside the toe region");

// Delp 1990 / SIMM default active force-length curve: the `defaultmuscle`
// block of SIMM's leg_r.msl (Delp's right-leg model; Delp et al. 1990 IEEE
// TBME 37:757-767 and Delp's 1990 Stanford thesis), as listed in
// shared/reference/zajac_curves.md section 1a and active_force_length.csv.
// The near-duplicate zeros at both ends are SIMM's padding, which keeps the
// spline flat where the curve meets zero.
constexpr int num_active_points = 15;
constexpr std::array<double, num_active_points> active_l = {
    0.000000, 0.401000, 0.402000, 0.403500, 0.527250, 0.628750, 0.718750, 0.861250,
    1.045000, 1.217500, 1.438750, 1.618750, 1.620000, 1.621000, 2.000000};
constexpr std::array<double, num_active_points> active_f = {
    0.000000, 0.000000, 0.000000, 0.000000, 0.226667, 0.636667, 0.856667, 0.950000,
    0.993333, 0.770000, 0.246667, 0.000000, 0.000000, 0.000000, 0.000000};
// outside this range the active curve is zero (the spline's own tails undershoot)
constexpr double active_l_min = 0.401;
constexpr double active_l_max = 1.621;

// Delp 1990 / SIMM default passive force-length curve, same source (leg_r.msl
// defaultmuscle), zajac_curves.md section 2 and passive_force_length.csv.
constexpr int num_passive_points = 13;
constexpr std::array<double, num_passive_points> passive_l = {
    0.800, 0.998, 0.999, 1.000, 1.100, 1.200, 1.300, 1.400, 1.500, 1.600, 1.601, 1.602, 2.000};
constexpr std::array<double, num_passive_points> passive_f = {
    0.000, 0.000, 0.000, 0.000, 0.035, 0.120, 0.260, 0.550, 1.170, 2.000, 2.000, 2.000, 2.000};

template <std::size_t N>
std::vector<double> to_vector(const std::array<double, N>& values) {
  return std::vector<double>(values.begin(), values.end());
}

// built once, on first use (thread-safe static initialisation)
const NaturalCubicSpline& active_spline() {
  static const NaturalCubicSpline spline(to_vector(active_l), to_vector(active_f));
  return spline;
}

const NaturalCubicSpline& passive_delp_spline() {
  static const NaturalCubicSpline spline(to_vector(passive_l), to_vector(passive_f));
  return spline;
}

// a spline value clamped at >= 0; where clamped, the slope is zero
CurveValue non_negative(const NaturalCubicSpline& spline, double x) {
  const double value = spline.value(x);
  if (!(value > 0.0)) return {0.0, 0.0};
  return {value, spline.derivative(x)};
}

// c1 max(strain, 0) with its knee rounded on 0 < strain < s_k (the knee
// strain): the slope rises as c1 g'(x), x = strain / s_k, with
// g'(x) = x^2 (18 - 32 x + 15 x^2) and g(x) = x^3 (6 - 8 x + 3 x^2), the
// quintic with g = g' = g'' = 0 at x = 0 and g = g' = 1, g'' = 0 at x = 1: the
// ramp meets 0 and c1 strain with equal value, slope and curvature (C2).
// g' > 0 on (0, 1] (18 - 32 x + 15 x^2 has no real root), at most 1.512 at x = 0.6.
CurveValue tendon_rounded_linear(double strain) {
  constexpr double knee = tendon_knee_strain;
  if (strain <= 0.0) return {0.0, 0.0};
  if (strain >= knee) return {tendon_toe_linear * strain, tendon_toe_linear};
  const double x = strain / knee;
  return {tendon_toe_linear * knee * x * x * x * (6.0 + x * (-8.0 + 3.0 * x)),
          tendon_toe_linear * x * x * (18.0 + x * (-32.0 + 15.0 * x))};
}

// toe polynomial of the tendon and its slope
constexpr double tendon_toe_value(double strain) {
  return strain * (tendon_toe_linear + tendon_toe_cubic * strain * strain);
}
constexpr double tendon_toe_slope(double strain) {
  return tendon_toe_linear + 3.0 * tendon_toe_cubic * strain * strain;
}
// the linear region continues the toe's end value and slope exactly (C1)
constexpr double tendon_toe_end_force = tendon_toe_value(tendon_toe_strain);
constexpr double tendon_linear_stiffness = tendon_toe_slope(tendon_toe_strain);

}  // namespace


double force_velocity_lengthening_rate() {
  // match the shortening branch's slope at 0, k / atan(k), with the
  // lengthening branch's, (F_ecc - 1) (2 / pi) k_e; both factors are > 0
  static const double rate =
      (force_velocity_shortening_rate / std::atan(force_velocity_shortening_rate)) /
      ((force_velocity_eccentric_plateau - 1.0) * 2.0 / pi);
  return rate;
}


CurveValue active_force_length(double l_norm) {
  if (std::isnan(l_norm)) return {l_norm, l_norm};
  if (l_norm <= active_l_min || l_norm >= active_l_max) return {0.0, 0.0};
  return non_negative(active_spline(), l_norm);
}


CurveValue passive_force_length(double l_norm) {
  if (std::isnan(l_norm)) return {l_norm, l_norm};
  if (l_norm < 1.0) return {0.0, 0.0};
  const double stretch = l_norm - 1.0;
  return {4.0 * stretch * stretch, 8.0 * stretch};
}


CurveValue passive_force_length_delp(double l_norm) {
  if (std::isnan(l_norm)) return {l_norm, l_norm};
  const NaturalCubicSpline& spline = passive_delp_spline();
  if (l_norm <= spline.x_min()) return {0.0, 0.0};
  // hold the last value rather than extrapolating the spline's end slope
  if (l_norm >= spline.x_max()) return {spline.knots_y().back(), 0.0};
  return non_negative(spline, l_norm);
}


CurveValue force_velocity(double v_norm) {
  if (v_norm <= -1.0) return {0.0, 0.0};
  if (v_norm <= 0.0) {
    // 1 + atan(k v) / atan(k): tends to 0 at v = -1, since atan is odd
    const double k = force_velocity_shortening_rate;
    const double atan_k = std::atan(k);  // > 0, see the static_assert
    const double kv = k * v_norm;
    return {1.0 + std::atan(kv) / atan_k, k / (atan_k * (1.0 + kv * kv))};
  }
  // 1 + (F_ecc - 1) (2 / pi) atan(k_e v); NaN ends up here and propagates
  const double k_e = force_velocity_lengthening_rate();
  const double amplitude = (force_velocity_eccentric_plateau - 1.0) * 2.0 / pi;
  const double kv = k_e * v_norm;
  // 1 + kv^2 >= 1; it may overflow to inf for huge v, giving slope 0
  return {1.0 + amplitude * std::atan(kv), amplitude * k_e / (1.0 + kv * kv)};
}


CurveValue tendon_force_strain(double strain) {
  if (std::isnan(strain)) return {strain, strain};
  if (strain <= 0.0) return {0.0, 0.0};
  if (strain <= tendon_toe_strain) {
    // the cubic term is C2 at 0 by itself: only the linear one needs rounding
    const CurveValue linear = tendon_rounded_linear(strain);
    const double cubic = tendon_toe_cubic * strain * strain;
    return {linear.value + cubic * strain, linear.slope + 3.0 * cubic};
  }
  return {tendon_toe_end_force + tendon_linear_stiffness * (strain - tendon_toe_strain),
          tendon_linear_stiffness};
}

}  // namespace myofem::muscle
