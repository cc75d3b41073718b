// The paper's observation on the frog clip (section 5.2, Fig. 15), measured:
// relaxed, the muscle bows under gravity; activated, it pulls taut and, with
// force-velocity, settles; without force-velocity (frog_sag_no_damping) it
// overshoots upward and rings like a plucked string. The measure is the mean
// vertical displacement of all nodes, from `myofem simulate --nset ALL`; the
// amplitudes (peak-to-peak after the pull, overshoot above the final position)
// are compared with the sag depth.

#include <gtest/gtest.h>

#include "run_command.hpp"

using myofem::testing::read_numeric_csv;
using myofem::testing::run_myofem;

namespace {

struct SagMeasures {
  double lowest_relaxed;     ///< cm, lowest mean uy before the activation at 1.5 s
  double highest_pulling;    ///< cm, highest mean uy in 1.5 .. 2 s
  double ringing;            ///< cm, peak-to-peak mean uy in 2 .. 3 s
  double overshoot;          ///< cm, highest mean uy after 1.6 s above the final mean uy
  int swings;                ///< reversals of mean uy after 1.6 s by more than 5% of the sag depth
  double final_force;        ///< dyne
};

SagMeasures measure(const std::string& scene_name) {
  const std::string csv = ::testing::TempDir() + "/" + scene_name + "_" + std::to_string(::getpid()) + ".csv";
  const auto r = run_myofem(std::string("simulate '") + MYOFEM_SOURCE_DIR + "/scenes/" + scene_name + ".toml' --csv '" +
                                csv + "' --nset ALL",
                            ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = read_numeric_csv(csv, header);
  EXPECT_EQ(header, "time_s,force_dyn,activation,ux,uy,uz");
  SagMeasures m{1e9, -1e9, 0.0, -1e9, 0, rows.empty() ? 0.0 : rows.back()[1]};
  const double final_uy = rows.empty() ? 0.0 : rows.back()[4];
  double low = 1e9, high = -1e9;
  for (const auto& row : rows) {
    const double t = row[0], uy = row[4];
    if (t < 1.5) m.lowest_relaxed = std::min(m.lowest_relaxed, uy);
    if (t >= 1.5 && t < 2.0) m.highest_pulling = std::max(m.highest_pulling, uy);
    if (t >= 2.0) {
      low = std::min(low, uy);
      high = std::max(high, uy);
    }
    if (t >= 1.6) m.overshoot = std::max(m.overshoot, uy - final_uy);
  }
  m.ringing = high - low;
  // swings: direction reversals of uy, ignoring wiggles below 5% of the sag depth
  const double hysteresis = 0.05 * std::max(-m.lowest_relaxed, 1e-6);
  double extreme = 0.0;
  int direction = 0;
  for (const auto& row : rows) {
    if (row[0] < 1.6) continue;
    const double uy = row[4];
    if (direction == 0) {
      extreme = uy;
      direction = 1;
    }
    if ((direction > 0 && uy > extreme) || (direction < 0 && uy < extreme)) extreme = uy;
    if (std::abs(uy - extreme) > hysteresis && (uy - extreme) * direction < 0) {
      direction = -direction;
      extreme = uy;
      ++m.swings;
    }
  }
  std::printf("%s: lowest relaxed %.3f cm, highest while pulling %.3f cm, ringing (p-p, 2-3 s) %.3f cm, "
              "overshoot above the final position %.3f cm, %d swings, force %.4g dyne\n",
              scene_name.c_str(), m.lowest_relaxed, m.highest_pulling, m.ringing, m.overshoot, m.swings,
              m.final_force);
  return m;
}

}  // namespace

TEST(FrogSag, SagsThenPullsTautAndForceVelocityStopsTheRinging) {
  const SagMeasures damped = measure("frog_sag");
  const SagMeasures plucked = measure("frog_sag_no_damping");
  // relaxed it bows well below its depth of 1 cm / 10; activated it pulls up
  EXPECT_LT(damped.lowest_relaxed, -0.5);
  EXPECT_GT(damped.highest_pulling, damped.lowest_relaxed + 0.5);
  EXPECT_NEAR(damped.final_force, 2.77e5, 0.02 * 2.77e5);  // taut: the tendons carry F0
  // with force-velocity it does not overshoot the straight line; without, it does and rings
  EXPECT_LT(damped.highest_pulling, 0.0);
  EXPECT_GT(plucked.highest_pulling, 0.05);
  EXPECT_GT(plucked.ringing, 3.0 * damped.ringing);
  // measured amplitudes against the sag depth (~1 cm): without force-velocity it
  // keeps swinging by more than a tenth of the sag, with it by under a twentieth
  const double sag = -damped.lowest_relaxed;
  EXPECT_GT(plucked.ringing, 0.1 * sag);
  EXPECT_LT(damped.ringing, 0.05 * sag);
  EXPECT_GT(plucked.overshoot, 0.15 * sag);
  EXPECT_LT(damped.overshoot, 0.06 * sag);
  EXPECT_GT(plucked.overshoot, 3.0 * damped.overshoot);
  // swings by more than 5% of the sag after the pull (measured: 22 without
  // force-velocity, the string's ringing; 4 with it, one slow small sway)
  EXPECT_GE(plucked.swings, 10);
  EXPECT_GE(plucked.swings, 3 * damped.swings);
}
