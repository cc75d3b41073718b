// The paper's observation on the frog clip (section 5.2, Fig. 15), measured:
// relaxed, the muscle bows under gravity; activated, it pulls taut and, with
// force-velocity, settles; without force-velocity (frog_sag_no_damping) it
// overshoots upward and rings like a plucked string. The measure is the mean
// vertical displacement of all nodes, from `myofem simulate --nset ALL`.

#include <gtest/gtest.h>

#include "run_command.hpp"

using myofem::testing::read_numeric_csv;
using myofem::testing::run_myofem;

namespace {

struct SagMeasures {
  double lowest_relaxed;     ///< cm, lowest mean uy before the activation at 1.5 s
  double highest_pulling;    ///< cm, highest mean uy in 1.5 .. 2 s
  double ringing;            ///< cm, peak-to-peak mean uy in 2 .. 3 s
  double final_force;        ///< dyne
};

SagMeasures measure(const std::string& scene_name) {
  const std::string csv = ::testing::TempDir() + "/" + scene_name + ".csv";
  const auto r = run_myofem(std::string("simulate '") + MYOFEM_SOURCE_DIR + "/scenes/" + scene_name + ".toml' --csv '" +
                                csv + "' --nset ALL",
                            ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = read_numeric_csv(csv, header);
  EXPECT_EQ(header, "time_s,force_dyn,activation,ux,uy,uz");
  SagMeasures m{1e9, -1e9, 0.0, rows.empty() ? 0.0 : rows.back()[1]};
  double low = 1e9, high = -1e9;
  for (const auto& row : rows) {
    const double t = row[0], uy = row[4];
    if (t < 1.5) m.lowest_relaxed = std::min(m.lowest_relaxed, uy);
    if (t >= 1.5 && t < 2.0) m.highest_pulling = std::max(m.highest_pulling, uy);
    if (t >= 2.0) {
      low = std::min(low, uy);
      high = std::max(high, uy);
    }
  }
  m.ringing = high - low;
  std::printf("%s: lowest relaxed %.3f cm, highest while pulling %.3f cm, ringing (p-p, 2-3 s) %.3f cm, force %.4g dyne\n",
              scene_name.c_str(), m.lowest_relaxed, m.highest_pulling, m.ringing, m.final_force);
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
}
