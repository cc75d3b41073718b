// Activation: the piecewise-linear schedule interpolates its knots and holds
// its ends; first-order activation dynamics follow the analytic response of
// da/dt = (u - a) / tau to a step of excitation (rise with the activation time
// constant, fall with the deactivation one).

#include <gtest/gtest.h>

#include <cmath>

#include "muscle/activation.hpp"

using namespace myofem::muscle;

TEST(Activation, ScheduleInterpolatesAndHolds) {
  const PiecewiseLinear schedule({0.1, 0.3, 0.5}, {0.0, 1.0, 0.4});
  EXPECT_DOUBLE_EQ(schedule(0.0), 0.0);
  EXPECT_DOUBLE_EQ(schedule(0.2), 0.5);
  EXPECT_DOUBLE_EQ(schedule(0.3), 1.0);
  EXPECT_NEAR(schedule(0.45), 0.55, 1e-15);
  EXPECT_DOUBLE_EQ(schedule(9.0), 0.4);
  EXPECT_THROW(PiecewiseLinear({0.0, 0.0}, {0.0, 1.0}), std::invalid_argument);
}

TEST(Activation, FirstOrderDynamicsMatchTheExponentialResponse) {
  const double on = 0.2, off = 0.6, tau_act = 0.01, tau_deact = 0.04;
  // a step up at `on` and down at `off` (1 microsecond ramps)
  const PiecewiseLinear excitation({on, on + 1e-6, off, off + 1e-6}, {0.0, 1.0, 1.0, 0.0});
  const Activation activation(excitation, {tau_act, tau_deact}, 1.0);
  EXPECT_NEAR(activation(on), 0.0, 1e-12);
  for (double t : {0.005, 0.01, 0.03, 0.1})
    EXPECT_NEAR(activation(on + t), 1.0 - std::exp(-t / tau_act), 2e-4) << t;
  const double at_off = 1.0 - std::exp(-(off - on) / tau_act);
  for (double t : {0.01, 0.04, 0.1})
    EXPECT_NEAR(activation(off + t), at_off * std::exp(-t / tau_deact), 2e-4) << t;
  // the kinks are the excitation's, not the fine integration grid
  EXPECT_EQ(activation.kinks().size(), 4u);
}
