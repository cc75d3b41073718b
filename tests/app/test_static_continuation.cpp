// `static` on a body held only by tendons that are slack at rest (the frog
// sag: its tangent is singular at u = 0, so Newton cannot start) reaches, by
// continuation, the state the relaxed dynamics settles to: simulated for 8 s
// from rest with activation 0, the muscle comes to rest on the same sag.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "run_command.hpp"

namespace fs = std::filesystem;
using myofem::testing::read_numeric_csv;
using myofem::testing::run_myofem;

TEST(StaticContinuation, SlackTendonSagIsTheRestStateOfTheDynamics) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("static_continuation_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // scenes/frog_sag.toml without its surfaces, relaxed throughout
  const std::string scene = (dir / "relaxed_sag.toml").string();
  std::ofstream(scene) << "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 6.0]\ndivisions = [1, 1, 4]\n"
                          "origin = [-0.5, -0.5, 0.0]\n"
                          "[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.49\ndensity = 1.04\n"
                          "[gravity]\nacceleration = [0.0, -980.0, 0.0]\n"
                          "[damping]\nmass = 2.0\nstiffness = 3e-4\n"
                          "[muscle]\nmax_isometric_force = 2.77e5\nmax_shortening_velocity = 1.0\n"
                          "activation = [[0.0, 0.0], [10.0, 0.0]]\n"
                          "[[tendon]]\nname = \"bone\"\nnset = \"ZMIN_CORNERS\"\ndirection = [0.0, 0.0, -1.0]\nrest_length = 0.5\n"
                          "[[tendon]]\nname = \"clamp\"\nnset = \"ZMAX_CORNERS\"\ndirection = [0.0, 0.0, 1.0]\nrest_length = 0.5\n"
                          "[simulation]\nduration = 8.0\noutput_interval = 1.0\nrtol = 1e-6\natol = 1e-7\n";
  const std::string static_csv = (dir / "static.csv").string(), nodal_csv = (dir / "nodal.csv").string();
  const auto s = run_myofem("static '" + scene + "' --csv '" + static_csv + "'", dir.string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const auto d = run_myofem("simulate '" + scene + "' --csv '" + (dir / "sim.csv").string() + "' --displacements '" +
                                nodal_csv + "'",
                            dir.string());
  ASSERT_EQ(d.exit_code, 0) << d.err;

  std::string header;
  const auto nodes = read_numeric_csv(static_csv, header);  // node,x,y,z,ux,uy,uz
  const auto rows = read_numeric_csv(nodal_csv, header);    // time_s, ux_<id>, uy_<id>, uz_<id>, ...
  ASSERT_FALSE(rows.empty());
  const auto& last = rows.back();
  ASSERT_NEAR(last[0], 8.0, 1e-9);
  ASSERT_EQ(last.size(), 1 + 3 * nodes.size());
  double largest = 0.0, worst = 0.0;
  for (std::size_t n = 0; n < nodes.size(); ++n)
    for (int c = 0; c < 3; ++c) {
      largest = std::max(largest, std::abs(nodes[n][4 + c]));
      worst = std::max(worst, std::abs(nodes[n][4 + c] - last[1 + 3 * n + c]));
    }
  std::printf("static sag: largest |u| %.6g cm; after 8 s of relaxed dynamics within %.3g cm of it\n", largest, worst);
  EXPECT_GT(largest, 0.5) << "it sags";
  // still settling at 5 s by ~2e-3 cm: 1e-3 of the sag tells the rest state from a passing one
  EXPECT_LT(worst, 1e-3 * largest);
  fs::remove_all(dir);
}
