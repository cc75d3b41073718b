// The paper's quick-release experiment (section 5.2, Fig. 14) on the frog
// scene, through the real command: at the release the force drops, then
// recovers toward the isometric force at the new length, ending within 2% of
// F0 fL(0.7833); without force-velocity it recovers markedly faster.

#include <gtest/gtest.h>

#include <filesystem>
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

/// Time after the release until the force first reaches `fraction` of its final value.
double recovery_time(const std::vector<Sample>& samples, double fraction) {
  const double target = fraction * samples.back().force;
  bool dropped = false;
  for (const auto& s : samples) {
    if (s.time <= release_time) continue;
    if (s.force < 0.5 * target) dropped = true;
    if (dropped && s.force >= target) return s.time - release_time;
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
