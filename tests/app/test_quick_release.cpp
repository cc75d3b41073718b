// The paper's quick-release experiment (section 5.2, Fig. 14) on the frog
// scene, through the real command: at the release the force drops, then
// recovers toward the isometric force at the new length, ending within 2% of
// F0 fL(0.7833); without force-velocity it recovers markedly faster.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "muscle/zajac_curves.hpp"
#include "run_command.hpp"

using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

constexpr double f0 = 2.77e5;          // dyne
constexpr double release_time = 0.3;   // s, as in the scene

struct Sample {
  double time, force, length;
};

std::vector<Sample> read_samples(const std::string& path) {
  std::istringstream in(read_text(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,force_dyn,length_norm");
  std::vector<Sample> samples;
  while (std::getline(in, line)) {
    Sample s{};
    char comma;
    std::istringstream fields(line);
    fields >> s.time >> comma >> s.force >> comma >> s.length;
    samples.push_back(s);
  }
  return samples;
}

/// How long after the release the force stays below `fraction` of its final
/// value: from its first sample under it to its first one back at it.
double recovery_time(const std::vector<Sample>& samples, double fraction) {
  const double target = fraction * samples.back().force;
  double dropped_at = -1.0;
  for (const auto& s : samples) {
    if (s.time <= release_time) continue;
    if (dropped_at < 0.0 && s.force < target) dropped_at = s.time;
    if (dropped_at >= 0.0 && s.force >= target) return s.time - dropped_at;
  }
  return 1e9;
}

}  // namespace

TEST(QuickRelease, DropsAndRecoversSlowlyTowardTheNewIsometricForce) {
  // its own folder: the experiment names its second CSV after the first
  const std::string dir = ::testing::TempDir() + "/quick_release_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string csv = dir + "/quick_release.csv";
  const auto r = run_myofem(std::string("experiment quick-release '") + MYOFEM_SOURCE_DIR +
                                "/scenes/frog_quick_release.toml' --csv '" + csv + "' --stats",
                            dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::printf("%s", r.err.c_str());
  const auto with_fv = read_samples(csv);
  const auto without_fv = read_samples(dir + "/quick_release_no_force_velocity.csv");
  ASSERT_GT(with_fv.size(), 100u);
  ASSERT_EQ(with_fv.size(), without_fv.size());

  // isometric before the release: F0 at rest length
  double before = 0.0;
  for (const auto& s : with_fv)
    if (s.time < release_time) before = s.force;
  EXPECT_NEAR(before, f0, 0.01 * f0);

  // it drops at the release ...
  double lowest = 1e300;
  for (const auto& s : with_fv)
    if (s.time > release_time && s.time < release_time + 0.05) lowest = std::min(lowest, s.force);
  EXPECT_LT(lowest, 0.5 * before);

  // ... and ends at the isometric force of the new length, on the stop
  const double expected = f0 * myofem::muscle::active_force_length(0.7833).value;
  EXPECT_NEAR(with_fv.back().force, expected, 0.02 * f0);
  EXPECT_NEAR(with_fv.back().length, 0.7833, 0.01);
  EXPECT_NEAR(without_fv.back().force, expected, 0.02 * f0);

  // force-velocity makes the recovery slow: without it, markedly faster
  const double slow = recovery_time(with_fv, 0.9), fast = recovery_time(without_fv, 0.9);
  std::printf("recovery to 90%%: %.4f s with force-velocity, %.4f s without\n", slow, fast);
  EXPECT_LT(slow, 0.5);
  EXPECT_GT(slow, 3.0 * fast);
}

// A released muscle never pulls harder than it held: not right after the
// release, not when it reaches the stop, with force-velocity or without,
// sampled every 0.1 ms. (With the tissue's Rayleigh beta on the stiff
// tendons, and the stop made by anchors that overtook the muscle's end, the
// first row after the release read 13 F0.)
TEST(QuickRelease, NeverPullsHarderThanItHeld) {
  const std::string dir = ::testing::TempDir() + "/quick_release_bound_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_quick_release.toml");
  text.replace(text.find("duration = 1.0 "), 15, "duration = 0.5 ");
  text.replace(text.find("output_interval = 0.001"), 23, "output_interval = 0.0001");
  const std::string scene = dir + "/bound.toml";
  std::ofstream(scene) << text;
  const std::string csv = dir + "/bound.csv";
  const auto r = run_myofem("experiment quick-release '" + scene + "' --csv '" + csv + "'", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string& path : {csv, dir + "/bound_no_force_velocity.csv"}) {
    const auto samples = read_samples(path);
    ASSERT_GT(samples.size(), 4000u) << path;
    double held = 0.0, after = 0.0, when = 0.0;
    for (const auto& s : samples) {
      if (s.time <= release_time) held = s.force;
      if (s.time > release_time && s.force > after) after = s.force, when = s.time;
    }
    std::printf("%s: held %.6g dyne, at most %.6g dyne after the release (t = %.4f s)\n", path.c_str(), held, after, when);
    EXPECT_NEAR(held, f0, 0.01 * f0) << path;
    EXPECT_LE(after, held) << path << " at t = " << when << " s";
  }
  std::filesystem::remove_all(dir);
}
