// The biceps flexion scenes through the real command: the paper's Fig. 17
// (kinematic: the forearm follows the muscle's end by inverse kinematics)
// and the dynamic coupling (the muscle's tendon lifts a forearm and a hand
// load through the elbow).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "run_command.hpp"

using myofem::testing::read_numeric_csv;
using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

const std::string scenes = std::string(MYOFEM_SOURCE_DIR) + "/scenes/";

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "/biceps_" + name + "_" + std::to_string(::getpid());
}

/// A copy of a shipped scene with one text replaced, asset paths made absolute.
std::string scene_copy(const std::string& scene, const std::string& from, const std::string& to,
                       const std::string& name) {
  std::string text = read_text(scenes + scene);
  if (!from.empty()) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  text = std::regex_replace(text, std::regex("\\.\\./assets/"), std::string(MYOFEM_SOURCE_DIR) + "/assets/");
  const std::string path = temp(name) + ".toml";
  std::ofstream(path) << text;
  return path;
}

int column(const std::string& header, const std::string& name) {
  std::stringstream fields(header);
  int index = 0;
  for (std::string f; std::getline(fields, f, ','); ++index)
    if (f == name) return index;
  return -1;
}

}  // namespace

TEST(BicepsFlexion, InfoReportsTheJointOfBothScenes) {
  const auto kinematic = run_myofem("info '" + scenes + "biceps_flexion.toml'", ::testing::TempDir());
  ASSERT_EQ(kinematic.exit_code, 0) << kinematic.err;
  EXPECT_NE(kinematic.out.find("\"coupling\": \"kinematic\""), std::string::npos) << kinematic.out;
  EXPECT_NE(kinematic.out.find("\"limits_deg\": [0, 150]"), std::string::npos) << kinematic.out;
  EXPECT_NE(kinematic.out.find("\"material\": \"neo_hookean\""), std::string::npos);
  const auto dynamic = run_myofem("info '" + scenes + "biceps_flexion_dynamic.toml'", ::testing::TempDir());
  ASSERT_EQ(dynamic.exit_code, 0) << dynamic.err;
  EXPECT_NE(dynamic.out.find("\"coupling\": \"dynamic\""), std::string::npos) << dynamic.out;
  // rod from the elbow to the hand (30.006 cm) plus the 1 kg load: (1600 / 3 + 1000) 900.36
  EXPECT_NE(dynamic.out.find("\"inertia_g_cm2\": 1380552"), std::string::npos) << dynamic.out;
  EXPECT_NE(dynamic.out.find("\"insertion_tendons\": 8"), std::string::npos);
}

// Activation shortens the biceps (its end rises) and the elbow angle grows
// monotonically; each row's angle is the one a brute-force scan of the
// joint's range finds nearest the muscle's end.
TEST(BicepsFlexion, KinematicForearmFollowsTheShorteningMuscle) {
  const std::string csv = temp("kinematic") + ".csv";
  const auto r = run_myofem("simulate '" + scenes + "biceps_flexion.toml' --nset YMIN --csv '" + csv + "'",
                            ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = read_numeric_csv(csv, header);
  const int angle = column(header, "elbow_angle_deg"), uy = column(header, "uy");
  ASSERT_GE(angle, 0) << header;
  ASSERT_GE(uy, 0) << header;
  ASSERT_GT(rows.size(), 50u);

  double previous = -1.0, largest_residual = 0.0;
  for (const auto& row : rows) {
    const double t = row[0], a = row[angle];
    if (t <= 0.3) {
      EXPECT_LT(a, 0.5) << "relaxed at t = " << t;
    }
    if (t > 0.3) {
      EXPECT_GE(a, previous - 1e-6) << "monotone at t = " << t;
    }
    previous = a;
    // the muscle's end: the YMIN face's rest centre plus its mean displacement
    const double ex = 1.6 + row[angle + 1], ey = -3.5 + row[angle + 2], ez = row[angle + 3];
    double best = 0.0, best_distance = 1e300;
    for (int k = 0; k <= 150000; ++k) {  // 0.001 degree steps over the limits
      const double phi = k * 1e-3 * M_PI / 180.0;
      const double px = 1.8286 * std::cos(phi) + 4.0 * std::sin(phi), py = 1.8286 * std::sin(phi) - 4.0 * std::cos(phi);
      const double dist = std::sqrt((px - ex) * (px - ex) + (py - ey) * (py - ey) + ez * ez);
      if (dist < best_distance) {
        best_distance = dist;
        best = k * 1e-3;
      }
    }
    EXPECT_NEAR(a, best, 2e-3) << "t = " << t;
    largest_residual = std::max(largest_residual, best_distance);
  }
  const auto& last = rows.back();
  std::printf("kinematic: final elbow angle %.3f deg, muscle end rose %.3f cm, largest insertion-end distance %.4f cm\n",
              last[angle], last[uy], largest_residual);
  EXPECT_GT(last[angle], 60.0);
  EXPECT_LT(last[angle], 150.0);
  EXPECT_GT(last[uy], 2.0) << "the biceps shortens";
}

namespace {

struct DynamicRun {
  double final_angle = 0.0;
  long steps = 0, newton_iterations = 0, convergence_failures = 0;
};

DynamicRun run_dynamic(const std::string& scene_path, const std::string& name) {
  DynamicRun run;
  const std::string csv = temp(name) + ".csv";
  const auto r = run_myofem("simulate '" + scene_path + "' --stats --csv '" + csv + "'", ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = read_numeric_csv(csv, header);
  const int angle = column(header, "elbow_angle_deg");
  EXPECT_GE(angle, 0);
  if (rows.empty() || angle < 0) return run;
  run.final_angle = rows.back()[angle];
  std::smatch m;
  const std::string log = r.out + r.err;
  if (std::regex_search(log, m, std::regex("steps ([0-9]+),.*newton iterations ([0-9]+), convergence failures ([0-9]+)"))) {
    run.steps = std::stol(m[1]);
    run.newton_iterations = std::stol(m[2]);
    run.convergence_failures = std::stol(m[3]);
  }
  return run;
}

}  // namespace

// The tendon lifts forearm and weight; a heavier weight flexes less; CVODE's
// Newton iteration on the coupled system converges in few iterations a step.
TEST(BicepsFlexion, DynamicFlexesAgainstTheHandLoadAndAHeavierLoadFlexesLess) {
  const DynamicRun light = run_dynamic(scenes + "biceps_flexion_dynamic.toml", "light");
  const DynamicRun heavy = run_dynamic(
      scene_copy("biceps_flexion_dynamic.toml", "hand_mass = 1000.0", "hand_mass = 3000.0", "heavy"), "heavy");
  std::printf("dynamic: final elbow angle %.3f deg with 1 kg, %.3f deg with 3 kg; %ld steps, %.3f Newton iterations "
              "a step, %ld convergence failures\n",
              light.final_angle, heavy.final_angle, light.steps,
              static_cast<double>(light.newton_iterations) / std::max(1L, light.steps), light.convergence_failures);
  EXPECT_GT(light.final_angle, 45.0);
  EXPECT_LT(light.final_angle, 150.0);
  EXPECT_GT(heavy.final_angle, 10.0);
  EXPECT_LT(heavy.final_angle, light.final_angle - 10.0);
  ASSERT_GT(light.steps, 0);
  EXPECT_LT(static_cast<double>(light.newton_iterations) / light.steps, 1.6);
  EXPECT_LT(light.convergence_failures, light.steps / 20);
}

TEST(BicepsFlexion, BadJointInputIsReportedWithItsLine) {
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"coupling = \"dynamic\"", "coupling = \"springy\"", "coupling"},
      {"limits_deg = [0.0, 150.0]", "limits_deg = [150.0, 0.0]", "limits_deg"},
      {"mass = 1600.0", "mass = 0.0", "mass"},
      {"axis = [0.0, 0.0, 1.0]", "axis = [0.0, 0.0, 0.0]", "axis"},
      {"hand_mass = 1000.0", "hand_mass = 1000.0\nhandmass = 2.0", "handmass"},
      {"body = \"forearm\"", "body = \"leg\"", "leg"},
      {"nset = \"YMIN\"", "nset = \"NOPE\"", "NOPE"},
  };
  int index = 0;
  for (const auto& c : cases) {
    // at a line's start: the header's comments mention some of these
    const std::string path =
        scene_copy("biceps_flexion_dynamic.toml", "\n" + c.from, "\n" + c.to, "bad" + std::to_string(index++));
    const auto r = run_myofem("info '" + path + "'", ::testing::TempDir());
    EXPECT_EQ(r.exit_code, 2) << c.to;
    EXPECT_NE(r.err.find("error: " + path + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// A kinematic joint's angle follows from the displacement, so a cached clip
// draws the forearm exactly as a simulating render does; a dynamic joint's
// angle is a state the cache (format 1) does not hold: refused, not drawn wrong.
TEST(BicepsFlexion, CachedKinematicClipRendersTheSameFramesAndDynamicIsRefused) {
  const std::string cache = temp("kinematic") + ".cache";
  const auto sim = run_myofem("simulate '" + scenes + "biceps_flexion.toml' --cache '" + cache + "'", ::testing::TempDir());
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const std::string direct = temp("direct"), cached = temp("cached");
  for (const auto& [dir, extra] : {std::pair{direct, std::string()}, std::pair{cached, " --from-cache '" + cache + "'"}}) {
    const auto r = run_myofem("render '" + scenes + "biceps_flexion.toml' --size 160x90 --frames 44:46 -o '" + dir + "'" + extra,
                              ::testing::TempDir());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* name : {"/frame_0044.png", "/frame_0045.png"}) {
    const std::string a = read_text(direct + name), b = read_text(cached + name);
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b) << name;
  }
  const auto refused = run_myofem("simulate '" + scenes + "biceps_flexion_dynamic.toml' --cache '" + temp("dynamic") +
                                      ".cache'",
                                  ::testing::TempDir());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("coupling = \"dynamic\""), std::string::npos) << refused.err;
}
