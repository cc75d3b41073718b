// `myofem simulate` at tight tolerances through a tendon going slack: the
// biceps' shoulder tendons (kinematic scene, just after the activation starts
// at 0.3 s) and its distal insertion tendons (dynamic scene, the arm resting
// on its 0-degree limit spring, and again as the activation starts) cross
// strain 0. While f_T's slope jumped there (0 to 8.92 F0 per unit strain), the
// tendons' stiffness-proportional damping force jumped too, and CVODE's step
// fell to ~1e-14 s (exit 1, "the integration stalled") at t = 0.302 s, 0.081 s
// and 0.309 s. With the knee rounded (tendon_knee_strain) every run must
// reach its end, and the tight run must agree with a looser one.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <regex>
#include <string>
#include <vector>

#include "run_command.hpp"

using myofem::testing::read_numeric_csv;
using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

constexpr double biceps_f0 = 1.05986e8;  // dyne, the scenes' max_isometric_force

std::string number(double value) {
  std::ostringstream out;
  out << value;  // 1e-10, 0.4: TOML floats
  return out.str();
}

/// A shipped biceps scene with its [simulation] duration and tolerances
/// replaced (atol = rtol / 10, cm, as tools/work_precision.py sets it).
std::string tight_scene(const std::string& scene, double duration, double rtol, const std::string& name) {
  std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/" + scene);
  const std::vector<std::pair<std::string, std::string>> edits = {
      {"duration = 2.0", "duration = " + number(duration)},
      {"rtol = 1e-5", "rtol = " + number(rtol)},
      {"atol = 1e-6", "atol = " + number(rtol / 10.0) + "\nmax_num_steps = 1000000"}};
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << scene << ": " << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  text = std::regex_replace(text, std::regex("\\.\\./assets/"), std::string(MYOFEM_SOURCE_DIR) + "/assets/");
  const std::string path = ::testing::TempDir() + "/tight_" + name + "_" + std::to_string(::getpid()) + ".toml";
  std::ofstream(path) << text;
  return path;
}

/// Runs the scene; the rows of time_s, force_dyn, ... (empty when it failed).
std::vector<std::vector<double>> simulate(const std::string& scene_path, const std::string& name) {
  const std::string csv = ::testing::TempDir() + "/tight_" + name + "_" + std::to_string(::getpid()) + ".csv";
  const auto r = run_myofem("simulate '" + scene_path + "' --csv '" + csv + "' --stats", ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  std::cout << "[ " << name << " ] " << r.err;  // CVODE's counters
  if (r.exit_code != 0) return {};
  std::string header;
  return read_numeric_csv(csv, header);
}

void expect_completes_and_converges(const std::string& scene, double duration, double rtol, const std::string& name) {
  const auto tight = simulate(tight_scene(scene, duration, rtol, name), name);
  ASSERT_FALSE(tight.empty());
  EXPECT_NEAR(tight.back()[0], duration, 1e-12);
  const auto loose = simulate(tight_scene(scene, duration, 1e3 * rtol, name + "_loose"), name + "_loose");
  ASSERT_EQ(loose.size(), tight.size());
  // the tendon force of the tight run is the looser one's to within that run's tolerance
  for (std::size_t i = 0; i < tight.size(); ++i) {
    ASSERT_TRUE(std::isfinite(tight[i][1])) << i;
    EXPECT_NEAR(tight[i][1], loose[i][1], 1e-4 * biceps_f0) << "t = " << tight[i][0];
  }
}

}  // namespace

TEST(TightTolerance, KinematicBicepsPastTheShoulderTendonsGoingSlack) {
  // stalled at t = 0.302 s at rtol 1e-10 (the first stop time, 0.3 s, as in the full run)
  expect_completes_and_converges("biceps_flexion.toml", 0.4, 1e-10, "biceps");
}

// The durations keep the full scene's stop times ahead of the stalls (the
// activation knots at 0.3 s and 1.3 s: CVODE sizes its first step after a
// restart by the distance to the next one), so the old code met the very
// step sequences that stalled.
TEST(TightTolerance, DynamicBicepsRestingOnItsLimitSpring) {
  // stalled at t = 0.081 s at rtol 1e-10
  expect_completes_and_converges("biceps_flexion_dynamic.toml", 0.34, 1e-10, "biceps_dynamic_rest");
}

TEST(TightTolerance, DynamicBicepsAsTheActivationStarts) {
  // stalled at t = 0.309 s at rtol 1e-9
  expect_completes_and_converges("biceps_flexion_dynamic.toml", 1.4, 1e-9, "biceps_dynamic_activation");
}
