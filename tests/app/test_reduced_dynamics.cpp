// Reduced dynamics ([reduction]) through the real command: everything
// downstream sees full displacements (the CSVs, the trajectory cache, render
// from it or simulating, export), --stats and --profile report the basis and
// its cost, the cache's fingerprint tells a reduced clip from a full one, and
// a scene with a dynamic [joint] reduces and follows the full model.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "run_command.hpp"

using myofem::testing::read_numeric_csv;
using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

const std::string scenes = std::string(MYOFEM_SOURCE_DIR) + "/scenes/";

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "/reduced_" + name + "_" + std::to_string(::getpid());
}

/// A shipped scene with texts replaced and `appended` at its end, asset paths absolute.
std::string scene_copy(const std::string& scene, const std::vector<std::pair<std::string, std::string>>& edits,
                       const std::string& appended, const std::string& name) {
  std::string text = read_text(scenes + scene);
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  text = std::regex_replace(text, std::regex("\\.\\./assets/"), std::string(MYOFEM_SOURCE_DIR) + "/assets/");
  const std::string path = temp(name) + ".toml";
  std::ofstream(path) << text << "\n" << appended;
  std::remove((temp(name) + ".basis").c_str());  // a basis an earlier run of this name kept: built afresh
  return path;
}

int column(const std::string& header, const std::string& name) {
  std::stringstream fields(header);
  int index = 0;
  for (std::string f; std::getline(fields, f, ','); ++index)
    if (f == name) return index;
  return -1;
}

std::string frame(const std::string& dir, int k) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%04d.png", k);
  return dir + name;
}

}  // namespace

TEST(ReducedDynamics, ClipCachesAndRendersFromFullDisplacements) {
  const std::vector<std::pair<std::string, std::string>> short_clip = {{"duration = 3.0", "duration = 0.4"},
                                                                       {"fps = 30.0", "fps = 10.0"}};
  const std::string scene = scene_copy("frog_sag.toml", short_clip, "[reduction]\nmodes = 8\n", "frog");
  const std::string full_scene = scene_copy("frog_sag.toml", short_clip, "", "frog_full");
  const std::string cache = temp("frog") + ".cache", csv = temp("frog") + ".csv", nodal = temp("frog_u") + ".csv";
  const auto sim = run_myofem("simulate '" + scene + "' --cache '" + cache + "' --csv '" + csv + "' --displacements '" +
                                  nodal + "' --stats --profile",
                              ::testing::TempDir());
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  // the basis and its cost
  EXPECT_NE(sim.err.find("reduction: basis "), std::string::npos) << sim.err;
  EXPECT_NE(sim.err.find("of 168 DOFs, linearised about the static equilibrium at t = 0"), std::string::npos) << sim.err;
  EXPECT_NE(sim.err.find("us per step"), std::string::npos) << sim.err;
  for (const char* section : {"reduction.build", "reduction.eigen", "reduction.equilibrium", "reduction.corrections",
                              "reduction.basis_size", "solve.reduced.force"})
    EXPECT_NE(sim.err.find(std::string("profile: ") + section), std::string::npos) << section << "\n" << sim.err;

  // every node's displacement, and the muscle sags (y down) as the full model's does
  std::string header;
  const auto rows = read_numeric_csv(nodal, header);
  ASSERT_EQ(rows.size(), 41u);  // 0.4 s every 0.01 s
  ASSERT_EQ(rows.front().size(), 1u + 168u);
  double lowest = 0.0;
  for (std::size_t i = 2; i < rows.back().size(); i += 3) lowest = std::min(lowest, rows.back()[i]);
  EXPECT_LT(lowest, -0.3);

  // render from the cache gives the simulating render's frames
  const std::string direct = temp("direct"), cached = temp("cached");
  const auto r = run_myofem("render '" + scene + "' --size 64x36 -o '" + direct + "'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto c = run_myofem("render '" + scene + "' --from-cache '" + cache + "' --size 64x36 -o '" + cached + "'",
                            ::testing::TempDir());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  for (int k = 0; k < 5; ++k) {
    const std::string a = read_text(frame(direct, k)), b = read_text(frame(cached, k));
    EXPECT_FALSE(a.empty()) << k;
    EXPECT_EQ(a, b) << "frame " << k;
  }
  // export sees the full mesh too
  const auto e = run_myofem("export '" + scene + "' --from-cache '" + cache + "' --vtu '" + temp("vtu") + "'",
                            ::testing::TempDir());
  EXPECT_EQ(e.exit_code, 0) << e.err;

  // the full scene's clip is another clip
  const auto refused = run_myofem("render '" + full_scene + "' --from-cache '" + cache + "' --frames 0:1 --size 32x18 -o '" +
                                      temp("refused") + "'",
                                  ::testing::TempDir());
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("fingerprint"), std::string::npos) << refused.err;
}

// the test: a scene with [reduction] and a dynamic joint works
TEST(ReducedDynamics, DynamicJointSceneFollowsTheFullModel) {
  const std::vector<std::pair<std::string, std::string>> shorter = {{"duration = 2.0", "duration = 1.2"}};
  const std::string reduced = scene_copy("biceps_flexion_dynamic.toml", shorter, "[reduction]\nmodes = 10\n", "biceps");
  const std::string full = scene_copy("biceps_flexion_dynamic.toml", shorter, "", "biceps_full");
  std::vector<std::vector<double>> angles;
  for (const std::string& scene : {reduced, full}) {
    const std::string csv = temp("biceps_angle") + ".csv";
    const auto sim = run_myofem("simulate '" + scene + "' --csv '" + csv + "' --stats", ::testing::TempDir());
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    std::string header;
    const auto rows = read_numeric_csv(csv, header);
    const int angle = column(header, "elbow_angle_deg");
    ASSERT_GE(angle, 0) << header;
    std::vector<double> series;
    for (const auto& row : rows) series.push_back(row[static_cast<std::size_t>(angle)]);
    angles.push_back(series);
    if (scene == reduced) {
      EXPECT_NE(sim.err.find("reduction: basis "), std::string::npos) << sim.err;
      EXPECT_NE(sim.err.find("of 241 DOFs"), std::string::npos) << sim.err;  // the muscle's 240 and the angle
    }
  }
  ASSERT_EQ(angles[0].size(), angles[1].size());
  double swept = 0.0, error = 0.0;
  for (std::size_t k = 0; k < angles[1].size(); ++k) {
    swept = std::max(swept, std::abs(angles[1][k] - angles[1][0]));
    error = std::max(error, std::abs(angles[0][k] - angles[1][k]));
  }
  std::printf("[ reduced  ] dynamic biceps: elbow swept %.2f deg, reduced off by at most %.3f deg\n", swept, error);
  EXPECT_GT(swept, 20.0);
  EXPECT_LT(error, 0.02 * swept);
}
