// The paper's tension-length experiment (section 5.1) on the frog scene,
// through the real command: fully active at rest length the muscle pulls F0
// within 1%; at every length the total and passive isometric forces follow
// the lumped Zajac model F0 (a fL + fPE) at the measured mean fiber length
// within 2% of F0; the developed force peaks near rest length.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "muscle/zajac_curves.hpp"
#include "run_command.hpp"

using myofem::testing::read_text;
using myofem::testing::run_myofem;
namespace muscle = myofem::muscle;

namespace {

constexpr double f0 = 2.77e5;  // dyne, the scene's F0


/// Runs the experiment on `scene` and checks every length against the model.
void expect_follows_the_lumped_model(const std::string& scene, const std::string& name) {
  const std::string csv = ::testing::TempDir() + "/tension_length_" + name + "_" + std::to_string(::getpid()) + ".csv";
  const auto r = run_myofem("experiment tension-length '" + scene + "' --csv '" + csv + "'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = myofem::testing::read_numeric_csv(csv, header);
  EXPECT_EQ(header,
            "length_norm,fiber_length_passive_norm,fiber_length_active_norm,passive_force_dyn,total_force_dyn,active_force_dyn");
  ASSERT_GE(rows.size(), 12u);
  EXPECT_LE(rows.front()[0], 0.5 + 1e-12);
  EXPECT_GE(rows.back()[0], 1.6 - 1e-12);

  double peak_length = 0.0, peak_force = 0.0;
  for (const auto& row : rows) {
    const double l_passive = row[1], l_active = row[2];
    const double passive_model = f0 * muscle::passive_force_length(l_passive).value;
    const double total_model = f0 * (muscle::active_force_length(l_active).value + muscle::passive_force_length(l_active).value);
    std::printf("length %.3f: total %.4g (model %.4g), passive %.4g (model %.4g)\n", row[0], row[4], total_model, row[3],
                passive_model);
    EXPECT_NEAR(row[3], passive_model, 0.02 * f0) << "length " << row[0];
    EXPECT_NEAR(row[4], total_model, 0.02 * f0) << "length " << row[0];
    EXPECT_NEAR(row[5], row[4] - row[3], 1e-6 * f0);
    if (row[5] > peak_force) {
      peak_force = row[5];
      peak_length = row[0];
    }
    if (std::abs(row[0] - 1.0) < 1e-12) {
      EXPECT_NEAR(row[4], f0, 0.01 * f0);
    }
  }
  EXPECT_NEAR(peak_length, 1.0, 0.051);
}

}  // namespace

TEST(TensionLength, FrogFollowsTheLumpedZajacModel) {
  expect_follows_the_lumped_model(std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_tension_length.toml", "frog");
}

// Eight bricks, gravity on (the sag clip's scene): relaxed, the muscle falls
// until its tendons catch it, where Newton cannot start from rest; the
// experiment then reaches each equilibrium by pseudo-transient continuation.
TEST(TensionLength, FinerFrogHangingUnderGravityFollowsItToo) {
  std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_sag.toml");
  const auto at = text.find("divisions = [1, 1, 4]");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 21, "divisions = [1, 1, 8]");
  for (auto asset = text.find("\"../assets/"); asset != std::string::npos; asset = text.find("\"../assets/"))
    text.replace(asset + 1, 2, MYOFEM_SOURCE_DIR);
  const std::string scene = ::testing::TempDir() + "/tension_length_hanging_" + std::to_string(::getpid()) + ".toml";
  std::ofstream(scene) << text;
  expect_follows_the_lumped_model(scene, "hanging");
}
