// Tests of the natural cubic spline and the Zajac/Hill muscle curves against
// independent references: the Delp/SIMM tables (tests/data/reference/*.csv,
// copied from shared/reference; their sources are listed in
// shared/reference/zajac_curves.md) and the sample values of zajac_curves.md,
// which were computed separately from this code.

#include "muscle/cubic_spline.hpp"
#include "muscle/zajac_curves.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#ifndef MYOFEM_TEST_DATA_DIR
#error "MYOFEM_TEST_DATA_DIR must name the tests/data folder"
#endif

namespace myofem::muscle {
namespace {

// a two-column CSV with a header line
struct Table {
  std::vector<double> x;
  std::vector<double> y;
};

Table read_reference(const std::string& name) {
  const std::string path = std::string(MYOFEM_TEST_DATA_DIR) + "/reference/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Table table;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    double x = 0.0;
    double y = 0.0;
    char comma = 0;
    if (!(fields >> x >> comma >> y) || comma != ',') {
      throw std::runtime_error("bad line in " + path + ": " + line);
    }
    table.x.push_back(x);
    table.y.push_back(y);
  }
  return table;
}

using Curve = CurveValue (*)(double);

// central difference with the step of the brief
double central_difference(Curve curve, double x, double h = 1e-6) {
  return (curve(x + h).value - curve(x - h).value) / (2.0 * h);
}

// -------------------------------------------------------------------------
// NaturalCubicSpline
// -------------------------------------------------------------------------

const std::vector<double> uneven_x = {-1.0, -0.3, 0.0, 0.05, 0.7, 1.9, 2.0, 3.5};
const std::vector<double> uneven_y = {0.2, -1.0, 0.5, 0.45, 2.0, -0.7, 0.1, 1.0};

TEST(NaturalCubicSpline, InterpolatesEveryKnotExactly) {
  const NaturalCubicSpline spline(uneven_x, uneven_y);
  ASSERT_EQ(spline.num_knots(), static_cast<int>(uneven_x.size()));
  for (std::size_t i = 0; i < uneven_x.size(); ++i) {
    EXPECT_DOUBLE_EQ(spline.value(uneven_x[i]), uneven_y[i]) << "knot " << i;
  }
}

TEST(NaturalCubicSpline, MatchesHandComputedThreeKnotSpline) {
  // (0,0), (1,1), (2,0): 4 M1 = 6 (-1 - 1) gives M1 = -3, so on [0, 1]
  // s = 1.5 t - 0.5 t^3: s(0.5) = 0.6875, s'(0) = 1.5, s'(1) = 0, s''(1) = -3
  const NaturalCubicSpline spline({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0});
  EXPECT_NEAR(spline.value(0.5), 0.6875, 1e-15);
  EXPECT_NEAR(spline.value(1.5), 0.6875, 1e-15);
  EXPECT_NEAR(spline.derivative(0.0), 1.5, 1e-15);
  EXPECT_NEAR(spline.derivative(1.0), 0.0, 1e-15);
  EXPECT_NEAR(spline.derivative(2.0), -1.5, 1e-15);
  EXPECT_NEAR(spline.second_derivative(1.0), -3.0, 1e-15);
}

TEST(NaturalCubicSpline, ReproducesAStraightLineExactly) {
  // a natural spline reproduces lines (not general cubics): s'' = 0 solves it
  std::vector<double> y;
  for (double x : uneven_x) y.push_back(0.75 - 2.5 * x);
  const NaturalCubicSpline spline(uneven_x, y);
  for (double x = -3.0; x <= 5.0; x += 0.0137) {
    EXPECT_NEAR(spline.value(x), 0.75 - 2.5 * x, 1e-13) << "x = " << x;
    EXPECT_NEAR(spline.derivative(x), -2.5, 1e-13) << "x = " << x;
    EXPECT_NEAR(spline.second_derivative(x), 0.0, 1e-12) << "x = " << x;
  }
}

TEST(NaturalCubicSpline, TwoKnotsGiveTheirLine) {
  const NaturalCubicSpline spline({1.0, 3.0}, {2.0, 6.0});
  EXPECT_DOUBLE_EQ(spline.value(2.0), 4.0);
  EXPECT_DOUBLE_EQ(spline.value(0.0), 0.0);
  EXPECT_DOUBLE_EQ(spline.derivative(2.0), 2.0);
}

TEST(NaturalCubicSpline, SecondDerivativeIsZeroAtTheEnds) {
  const NaturalCubicSpline spline(uneven_x, uneven_y);
  EXPECT_NEAR(spline.second_derivative(uneven_x.front()), 0.0, 1e-12);
  EXPECT_NEAR(spline.second_derivative(uneven_x.back()), 0.0, 1e-12);
  // and approaching the ends from inside
  EXPECT_NEAR(spline.second_derivative(uneven_x.front() + 1e-9), 0.0, 1e-6);
  EXPECT_NEAR(spline.second_derivative(uneven_x.back() - 1e-9), 0.0, 1e-6);
}

TEST(NaturalCubicSpline, IsTwiceContinuouslyDifferentiableAtInteriorKnots) {
  const NaturalCubicSpline spline(uneven_x, uneven_y);
  const double eps = 1e-9;
  for (std::size_t i = 1; i + 1 < uneven_x.size(); ++i) {
    const double x = uneven_x[i];
    EXPECT_NEAR(spline.value(x - eps), spline.value(x + eps), 1e-7) << "knot " << i;
    EXPECT_NEAR(spline.derivative(x - eps), spline.derivative(x + eps), 1e-6) << "knot " << i;
    EXPECT_NEAR(spline.second_derivative(x - eps), spline.second_derivative(x + eps), 1e-5)
        << "knot " << i;
  }
}

TEST(NaturalCubicSpline, DerivativesMatchFiniteDifferences) {
  const NaturalCubicSpline spline(uneven_x, uneven_y);
  const double h = 1e-6;
  for (double x = -1.5; x <= 4.0; x += 0.0173) {
    const double fd = (spline.value(x + h) - spline.value(x - h)) / (2.0 * h);
    const double fd2 = (spline.derivative(x + h) - spline.derivative(x - h)) / (2.0 * h);
    EXPECT_NEAR(spline.derivative(x), fd, 1e-6 * (1.0 + std::abs(fd))) << "x = " << x;
    EXPECT_NEAR(spline.second_derivative(x), fd2, 1e-5 * (1.0 + std::abs(fd2))) << "x = " << x;
  }
}

TEST(NaturalCubicSpline, ExtrapolatesLinearlyWithTheEndSlopes) {
  const NaturalCubicSpline spline(uneven_x, uneven_y);
  const double left_slope = spline.derivative(uneven_x.front());
  const double right_slope = spline.derivative(uneven_x.back() - 1e-12);
  for (double step : {0.1, 1.0, 10.0}) {
    EXPECT_NEAR(spline.value(uneven_x.front() - step), uneven_y.front() - step * left_slope,
                1e-12 * (1.0 + step));
    EXPECT_NEAR(spline.value(uneven_x.back() + step), uneven_y.back() + step * right_slope,
                1e-9 * (1.0 + step));
    EXPECT_DOUBLE_EQ(spline.derivative(uneven_x.front() - step), left_slope);
    EXPECT_NEAR(spline.derivative(uneven_x.back() + step), right_slope, 1e-9);
    EXPECT_EQ(spline.second_derivative(uneven_x.back() + step), 0.0);
  }
}

TEST(NaturalCubicSpline, EigenAndVectorConstructorsAgree) {
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(
      uneven_x.data(), static_cast<Eigen::Index>(uneven_x.size()));
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(
      uneven_y.data(), static_cast<Eigen::Index>(uneven_y.size()));
  const NaturalCubicSpline from_eigen(x, y);
  const NaturalCubicSpline from_vector(uneven_x, uneven_y);
  for (double t = -2.0; t <= 4.0; t += 0.05) {
    EXPECT_EQ(from_eigen.value(t), from_vector.value(t));
    EXPECT_EQ(from_eigen.derivative(t), from_vector.derivative(t));
  }
}

TEST(NaturalCubicSpline, RejectsBadKnots) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  using V = std::vector<double>;
  EXPECT_THROW(NaturalCubicSpline(V{0.0, 1.0, 1.0}, V{0.0, 1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(NaturalCubicSpline(V{0.0, 2.0, 1.0}, V{0.0, 1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(NaturalCubicSpline(V{0.0, 1.0}, V{0.0, 1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(NaturalCubicSpline(V{0.0}, V{0.0}), std::invalid_argument);
  EXPECT_THROW(NaturalCubicSpline(V{}, V{}), std::invalid_argument);
  EXPECT_THROW(NaturalCubicSpline(V{0.0, nan}, V{0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(NaturalCubicSpline(V{0.0, 1.0}, V{inf, 1.0}), std::invalid_argument);
}

// -------------------------------------------------------------------------
// active force-length
// -------------------------------------------------------------------------

TEST(ZajacCurves, ActiveForceLengthInterpolatesEveryDelpKnot) {
  const Table delp = read_reference("active_force_length.csv");
  ASSERT_EQ(delp.x.size(), 15u);
  for (std::size_t i = 0; i < delp.x.size(); ++i) {
    EXPECT_NEAR(active_force_length(delp.x[i]).value, delp.y[i], 1e-12) << "l = " << delp.x[i];
  }
}

TEST(ZajacCurves, ActiveForceLengthMatchesIndependentSamples) {
  // zajac_curves.md 1a, given to 3 decimals
  const std::vector<std::pair<double, double>> samples = {
      {0.5, 0.139}, {0.6, 0.525}, {0.7, 0.826}, {0.8, 0.927}, {0.9, 0.967}, {1.1, 0.954},
      {1.2, 0.805}, {1.3, 0.584}, {1.4, 0.338}, {1.5, 0.120}, {1.6, 0.004}};
  for (const auto& [l, f] : samples) {
    EXPECT_NEAR(active_force_length(l).value, f, 1e-3) << "l = " << l;
  }
  // f(1) = 1.0002 and the peak is 1.0004 near l = 1.007: no renormalisation
  EXPECT_NEAR(active_force_length(1.0).value, 1.0002, 1e-4);
  double peak = 0.0;
  double peak_l = 0.0;
  for (double l = 0.9; l <= 1.1; l += 1e-4) {
    if (active_force_length(l).value > peak) {
      peak = active_force_length(l).value;
      peak_l = l;
    }
  }
  EXPECT_NEAR(peak, 1.0004, 1e-4);
  EXPECT_NEAR(peak_l, 1.007, 2e-3);
}

TEST(ZajacCurves, ActiveForceLengthIsTheNaturalSplineOfTheTable) {
  // the same table through the spline class, independent of the .cpp's copy
  const Table delp = read_reference("active_force_length.csv");
  const NaturalCubicSpline spline(delp.x, delp.y);
  EXPECT_NEAR(spline.second_derivative(delp.x.front()), 0.0, 1e-12);
  EXPECT_NEAR(spline.second_derivative(delp.x.back()), 0.0, 1e-12);
  for (double l = 0.41; l <= 1.61; l += 0.001) {
    EXPECT_NEAR(active_force_length(l).value, std::max(0.0, spline.value(l)), 1e-12);
  }
}

TEST(ZajacCurves, ActiveForceLengthIsZeroOutsideItsRangeAndNeverNegative) {
  for (double l = -1.0; l <= 3.0; l += 0.0005) {
    const CurveValue f = active_force_length(l);
    EXPECT_GE(f.value, 0.0) << "l = " << l;
    EXPECT_LE(f.value, 1.001) << "l = " << l;
    if (l <= 0.401 || l >= 1.621) {
      EXPECT_EQ(f.value, 0.0) << "l = " << l;
      EXPECT_EQ(f.slope, 0.0) << "l = " << l;
    }
    if (f.value == 0.0) {
      EXPECT_EQ(f.slope, 0.0) << "l = " << l;
    }
  }
}

// -------------------------------------------------------------------------
// passive force-length
// -------------------------------------------------------------------------

TEST(ZajacCurves, PassiveForceLengthIsThePapersQuadratic) {
  for (double l : {1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6}) {
    EXPECT_NEAR(passive_force_length(l).value, 4.0 * (l - 1.0) * (l - 1.0), 1e-14) << l;
    EXPECT_NEAR(passive_force_length(l).slope, 8.0 * (l - 1.0), 1e-14) << l;
  }
  EXPECT_NEAR(passive_force_length(1.5).value, 1.0, 1e-14);
  for (double l = 0.0; l < 1.0; l += 0.01) {
    EXPECT_EQ(passive_force_length(l).value, 0.0) << l;
    EXPECT_EQ(passive_force_length(l).slope, 0.0) << l;
  }
}

TEST(ZajacCurves, DelpPassiveForceLengthInterpolatesTheSimmTable) {
  const Table simm = read_reference("passive_force_length.csv");
  for (std::size_t i = 0; i < simm.x.size(); ++i) {
    EXPECT_NEAR(passive_force_length_delp(simm.x[i]).value, simm.y[i], 1e-12)
        << "l = " << simm.x[i];
  }
  for (double l = 0.0; l <= 3.0; l += 0.001) {
    EXPECT_GE(passive_force_length_delp(l).value, 0.0) << l;
  }
  EXPECT_EQ(passive_force_length_delp(0.5).value, 0.0);
  EXPECT_EQ(passive_force_length_delp(2.5).value, 2.0);
  EXPECT_EQ(passive_force_length_delp(2.5).slope, 0.0);
}

// -------------------------------------------------------------------------
// force-velocity
// -------------------------------------------------------------------------

TEST(ZajacCurves, ForceVelocityDefiningPoints) {
  EXPECT_EQ(force_velocity(0.0).value, 1.0);
  EXPECT_EQ(force_velocity(-1.0).value, 0.0);
  EXPECT_EQ(force_velocity(-2.0).value, 0.0);
  EXPECT_EQ(force_velocity(-2.0).slope, 0.0);
  EXPECT_NEAR(force_velocity(-1.0 + 1e-12).value, 0.0, 1e-10);  // continuous at -1
  // k_e computed from the C1 condition (zajac_curves.md 3b: 7.148)
  EXPECT_NEAR(force_velocity_lengthening_rate(), 7.148, 1e-3);
}

TEST(ZajacCurves, ForceVelocityMatchesIndependentSamples) {
  // zajac_curves.md 3b, given to 3 decimals
  const std::vector<std::pair<double, double>> samples = {
      {-0.75, 0.046}, {-0.5, 0.133}, {-0.25, 0.348}, {-0.1, 0.662}, {-0.05, 0.822}, {0.05, 1.175},
      {0.1, 1.316},   {0.25, 1.540}, {0.5, 1.661},   {1.0, 1.729},  {2.0, 1.764}};
  for (const auto& [v, f] : samples) {
    EXPECT_NEAR(force_velocity(v).value, f, 1e-3) << "v = " << v;
  }
}

TEST(ZajacCurves, ForceVelocityShorteningStaysNearHillsHyperbola) {
  // SIMM's shortening table is Hill's a/F0 = 0.25 hyperbola; the arctan with
  // k = 5 departs from it by at most 0.037 on [-1, 0] (zajac_curves.md 3b)
  const Table simm = read_reference("force_velocity.csv");
  for (std::size_t i = 0; i < simm.x.size(); ++i) {
    if (simm.x[i] > 0.0) continue;
    EXPECT_NEAR(force_velocity(simm.x[i]).value, simm.y[i], 0.0375) << "v = " << simm.x[i];
  }
}

TEST(ZajacCurves, ForceVelocityIsMonotoneAndC1AtZero) {
  double previous = force_velocity(-1.0).value;
  for (double v = -1.0 + 1e-3; v <= 5.0; v += 1e-3) {
    const CurveValue f = force_velocity(v);
    EXPECT_GT(f.value, previous) << "v = " << v;
    EXPECT_GT(f.slope, 0.0) << "v = " << v;
    EXPECT_LT(f.value, force_velocity_eccentric_plateau) << "v = " << v;
    previous = f.value;
  }
  // left and right slopes at 0 agree (both k / atan(k) = 3.641)
  const double left = force_velocity(0.0).slope;
  const double right = force_velocity(1e-300).slope;
  EXPECT_NEAR(left, right, 1e-12);
  EXPECT_NEAR(left, 5.0 / std::atan(5.0), 1e-12);
  EXPECT_NEAR(left, 3.641, 1e-3);
  // and one-sided finite differences agree with them
  const double h = 1e-7;
  EXPECT_NEAR((force_velocity(0.0).value - force_velocity(-h).value) / h, left, 1e-5);
  EXPECT_NEAR((force_velocity(h).value - force_velocity(0.0).value) / h, right, 1e-5);
}

TEST(ZajacCurves, ForceVelocityApproachesTheEccentricPlateau) {
  EXPECT_DOUBLE_EQ(force_velocity_eccentric_plateau, 1.8);
  EXPECT_DOUBLE_EQ(force_velocity_shortening_rate, 5.0);
  EXPECT_NEAR(force_velocity(1e3).value, 1.8, 1e-4);
  EXPECT_NEAR(force_velocity(1e8).value, 1.8, 1e-8);
  const CurveValue at_infinity = force_velocity(std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(at_infinity.value, 1.8);
  EXPECT_EQ(at_infinity.slope, 0.0);
  EXPECT_EQ(force_velocity(-std::numeric_limits<double>::infinity()).value, 0.0);
}

// -------------------------------------------------------------------------
// tendon force-strain
// -------------------------------------------------------------------------

TEST(ZajacCurves, TendonForceStrainFollowsTheSimmToe) {
  const Table simm = read_reference("tendon_force_strain.csv");
  int num_toe_points = 0;
  for (std::size_t i = 0; i < simm.x.size(); ++i) {
    const double eps = simm.x[i];
    if (eps <= 0.0 || eps > tendon_toe_strain + 1e-12) continue;
    EXPECT_NEAR(tendon_force_strain(eps).value, simm.y[i], 0.0017) << "eps = " << eps;
    ++num_toe_points;
  }
  EXPECT_EQ(num_toe_points, 9);
  // beyond the toe SIMM is linear up to (9.2, 345)
  EXPECT_NEAR(tendon_force_strain(1.0).slope, (345.0 - 0.227) / (9.2 - 0.0123), 1e-3);
  EXPECT_NEAR(tendon_force_strain(9.2).value, 345.0, 0.05);
}

TEST(ZajacCurves, TendonForceStrainDefiningPoints) {
  // F0 at eps = 0.033, Zajac's eps0 (zajac_curves.md 4a/4b)
  EXPECT_NEAR(tendon_force_strain(0.033).value, 1.004, 1e-3);
  EXPECT_NEAR(tendon_force_strain(0.0329).value, 1.0, 1e-3);
  EXPECT_NEAR(tendon_force_strain(tendon_toe_strain).value, 0.227, 1e-5);
  // zero in compression, and at the slack length itself
  for (double eps : {-1.0, -0.01, -1e-9, 0.0}) {
    EXPECT_EQ(tendon_force_strain(eps).value, 0.0) << eps;
    EXPECT_EQ(tendon_force_strain(eps).slope, 0.0) << eps;
  }
  // past the rounded knee, the toe is zajac_curves.md 4b's polynomial itself
  for (double eps : {tendon_knee_strain, 0.001, 0.005, 0.0123}) {
    EXPECT_NEAR(tendon_force_strain(eps).value, 8.920 * eps + 63025.0 * eps * eps * eps, 1e-14) << eps;
    EXPECT_NEAR(tendon_force_strain(eps).slope, 8.920 + 3.0 * 63025.0 * eps * eps, 1e-11) << eps;
  }
}

// the knee at strain 0 is rounded so that the tendon's stiffness (and its
// stiffness-proportional damping force) does not jump as it goes slack
TEST(ZajacCurves, TendonForceStrainIsC2AcrossTheRoundedKnee) {
  const double knee = tendon_knee_strain;
  EXPECT_LE(knee, 5e-4);  // inside SIMM's first toe interval (0, 0.00131)
  const auto piecewise = [](double eps) {  // zajac_curves.md 4b as written
    return eps <= 0.0 ? 0.0 : 8.920 * eps + 63025.0 * eps * eps * eps;
  };
  double largest_change = 0.0, previous = 0.0, stiffest = 0.0;
  for (double eps = -knee; eps <= 2.0 * knee; eps += knee / 1000.0) {
    const CurveValue f = tendon_force_strain(eps);
    EXPECT_GE(f.value, previous) << eps;  // monotone, never pushing
    EXPECT_GE(f.slope, 0.0) << eps;
    EXPECT_LE(f.value, piecewise(eps) + 1e-15) << eps;  // the rounding only lowers it
    EXPECT_NEAR(f.slope, central_difference(&tendon_force_strain, eps, 1e-8), 1e-6) << eps;
    largest_change = std::max(largest_change, piecewise(eps) - f.value);
    stiffest = std::max(stiffest, f.slope);
    previous = f.value;
  }
  // max of x - g(x) for the quintic ramp is 0.1975 at x = 1/3 (8.8e-4 F0 for s_k = 5e-4)
  EXPECT_GT(largest_change, 0.197 * 8.920 * knee);
  EXPECT_LT(largest_change, 0.198 * 8.920 * knee + 63025.0 * knee * knee * knee);
  // c1 g'(0.6) = 1.512 c1, plus the cubic's slope 3 c3 (0.6 s_k)^2 there
  EXPECT_NEAR(stiffest, 1.512 * 8.920 + 3.0 * 63025.0 * 0.36 * knee * knee, 0.01);
  // value, slope and curvature continuous at both ends of the knee
  const double h = 1e-7;
  for (double end : {0.0, knee}) {
    const CurveValue below = tendon_force_strain(std::nextafter(end, -1.0));
    const CurveValue above = tendon_force_strain(std::nextafter(end, 1.0));
    EXPECT_NEAR(below.value, above.value, 1e-15) << end;
    EXPECT_NEAR(below.slope, above.slope, 1e-9) << end;
    const double curvature_below = (tendon_force_strain(end).slope - tendon_force_strain(end - h).slope) / h;
    const double curvature_above = (tendon_force_strain(end + h).slope - tendon_force_strain(end).slope) / h;
    // one-sided differences of a C2 slope differ by about h times the third
    // derivative (36 c1 / s_k^2 = 1.3e9 at the ends: 130) plus the cubic's
    // 6 c3 h; a kink in the slope would make them differ by c1 / s_k = 1.8e4
    EXPECT_NEAR(curvature_below, curvature_above, 200.0) << end;
  }
}

TEST(ZajacCurves, TendonForceStrainIsC1AtTheToeEnd) {
  const double eps = tendon_toe_strain;
  const double below = std::nextafter(eps, 0.0);
  const double above = std::nextafter(eps, 1.0);
  EXPECT_NEAR(tendon_force_strain(below).value, tendon_force_strain(above).value, 1e-14);
  EXPECT_NEAR(tendon_force_strain(below).slope, tendon_force_strain(above).slope, 1e-9);
  EXPECT_NEAR(tendon_force_strain(above).slope, 37.525, 1e-3);
}

TEST(ZajacCurves, TendonForceStrainIsMonotone) {
  double previous = 0.0;
  for (double eps = tendon_knee_strain + 1e-4; eps <= 0.1; eps += 1e-4) {
    const CurveValue f = tendon_force_strain(eps);
    EXPECT_GT(f.value, previous) << eps;
    EXPECT_GE(f.slope, 8.92) << eps;
    previous = f.value;
  }
}

TEST(ZajacCurves, NanPropagates) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (Curve curve : {&active_force_length, &passive_force_length, &passive_force_length_delp,
                      &force_velocity, &tendon_force_strain}) {
    EXPECT_TRUE(std::isnan(curve(nan).value));
    EXPECT_TRUE(std::isnan(curve(nan).slope));
  }
}

// -------------------------------------------------------------------------
// every slope against a central finite difference, away from kinks
// -------------------------------------------------------------------------

struct SlopeCase {
  const char* curve_name;
  Curve curve;
  double x;
};

void PrintTo(const SlopeCase& c, std::ostream* os) { *os << c.curve_name << "(" << c.x << ")"; }

// points on [lo, hi] with a step, skipping those within `margin` of a kink
std::vector<SlopeCase> sweep(const char* name, Curve curve, double lo, double hi, double step,
                             const std::vector<double>& kinks, double margin = 1e-4) {
  std::vector<SlopeCase> cases;
  const int num_points = static_cast<int>(std::floor((hi - lo) / step)) + 1;
  for (int i = 0; i < num_points; ++i) {
    const double x = lo + i * step;
    bool near_kink = false;
    for (double kink : kinks) near_kink = near_kink || std::abs(x - kink) < margin;
    if (!near_kink) cases.push_back({name, curve, x});
  }
  return cases;
}

std::vector<SlopeCase> slope_cases() {
  std::vector<SlopeCase> all;
  auto append = [&all](const std::vector<SlopeCase>& more) {
    all.insert(all.end(), more.begin(), more.end());
  };
  // active: kinks where the clamp to 0 starts (range ends and the padding)
  append(sweep("active_force_length", &active_force_length, 0.0, 2.2, 0.0123,
               {0.401, 0.402, 0.4035, 1.61875, 1.62, 1.621}, 2e-3));
  append(sweep("passive_force_length", &passive_force_length, 0.0, 2.0, 0.0111, {1.0}));
  append(sweep("passive_force_length_delp", &passive_force_length_delp, 0.7, 2.2, 0.0107,
               {0.8, 0.998, 0.999, 1.0, 1.6, 1.601, 1.602, 2.0}, 2e-3));
  append(sweep("force_velocity", &force_velocity, -1.5, 3.0, 0.0127, {-1.0}));
  // the rounded knee (0 < eps < s_k, third derivative ~1e9) has its own finer check
  append(sweep("tendon_force_strain", &tendon_force_strain, -0.01, 0.06, 0.00037, {0.5 * tendon_knee_strain},
               0.5 * tendon_knee_strain + 2e-5));
  return all;
}

class CurveSlope : public ::testing::TestWithParam<SlopeCase> {};

TEST_P(CurveSlope, MatchesCentralDifference) {
  const SlopeCase& c = GetParam();
  const double fd = central_difference(c.curve, c.x);
  const double slope = c.curve(c.x).slope;
  EXPECT_NEAR(slope, fd, 1e-6 * (1.0 + std::abs(fd)));
}

INSTANTIATE_TEST_SUITE_P(ZajacCurves, CurveSlope, ::testing::ValuesIn(slope_cases()));

}  // namespace
}  // namespace myofem::muscle
