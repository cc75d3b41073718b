// The biceps flexion scenes through the real command: the paper's Fig. 17
// (kinematic: the forearm follows the muscle's end by inverse kinematics)
// and the dynamic coupling (the muscle's tendon lifts a forearm and a hand
// load through the elbow).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <unistd.h>
#include <fstream>
#include <regex>

#include "little_endian.hpp"
#include "run_command.hpp"

using myofem::testing::little_endian;
using myofem::testing::read_numeric_csv;
using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

const std::string scenes = std::string(MYOFEM_SOURCE_DIR) + "/scenes/";

std::string temp(const std::string& name) {
  return ::testing::TempDir() + "/biceps_" + name + "_" + std::to_string(::getpid());
}

/// A copy of a shipped scene with texts replaced, asset paths made absolute.
std::string scene_copy(const std::string& scene, const std::vector<std::pair<std::string, std::string>>& edits,
                       const std::string& name) {
  std::string text = read_text(scenes + scene);
  for (const auto& [from, to] : edits) {
    if (from.empty()) continue;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  text = std::regex_replace(text, std::regex("\\.\\./assets/"), std::string(MYOFEM_SOURCE_DIR) + "/assets/");
  const std::string path = temp(name) + ".toml";
  std::ofstream(path) << text;
  return path;
}

std::string scene_copy(const std::string& scene, const std::string& from, const std::string& to,
                       const std::string& name) {
  return scene_copy(scene, {{from, to}}, name);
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

/// The angle `static` reports for the [joint], degrees (NaN when it says none).
double static_joint_angle(const std::string& scene, const std::string& name) {
  const auto r = run_myofem("static '" + scene + "' --csv '" + temp(name + ".csv") + "'", ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::smatch m;
  if (!std::regex_search(r.err, m, std::regex("\\[joint\\] 'forearm' at (\\S+) deg"))) {
    ADD_FAILURE() << "no joint angle in: " << r.err;
    return std::nan("");
  }
  return std::stod(m[1]);
}

// Statics of the muscle and the forearm together, against the dynamics run
// to rest (CVODE's integration and the static Newton/continuation solve
// share only the force model): held at activation 0.3 the forearm settles
// where `static` puts it; relaxed it hangs straight down on its limit (0 deg).
TEST(BicepsFlexion, DynamicJointStaticsMatchTheDynamicsAtRest) {
  const double held = static_joint_angle(
      scene_copy("biceps_flexion_dynamic.toml",
                 "activation = [[0.0, 0.0], [0.3, 0.0], [1.3, 0.3], [2.0, 0.3]]", "activation = [[0.0, 0.3]]", "held"),
      "held");
  const std::string settling = scene_copy(
      "biceps_flexion_dynamic.toml",
      {{"activation = [[0.0, 0.0], [0.3, 0.0], [1.3, 0.3], [2.0, 0.3]]", "activation = [[0.0, 0.0], [0.3, 0.0], [0.6, 0.3]]"},
       {"duration = 2.0", "duration = 4.0"}},
      "settling");
  const DynamicRun rest = run_dynamic(settling, "settling");
  std::printf("activation 0.3: static %.4f deg, dynamics at 4 s %.4f deg\n", held, rest.final_angle);
  EXPECT_GT(held, 45.0);
  EXPECT_NEAR(held, rest.final_angle, 0.02);

  const double relaxed = static_joint_angle(scenes + "biceps_flexion_dynamic.toml", "relaxed");
  EXPECT_NEAR(relaxed, 0.0, 0.5);
  // the kinematic joint follows the muscle's end: at rest, the rest angle
  EXPECT_NEAR(static_joint_angle(scenes + "biceps_flexion.toml", "kinematic"), 0.0, 1e-6);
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
// draws the forearm exactly as a simulating render does.
TEST(BicepsFlexion, CachedKinematicClipRendersTheSameFrames) {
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
}

namespace {

std::string frame_name(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%04d.png", frame);
  return name;
}

}  // namespace

// A dynamic joint's angle is a state: the cache (format 2) stores it and its
// rate with every frame (checked here against the --csv of the same scene),
// frames drawn from the cache in two splits are those of a simulating render,
// and `export` turns the forearm's props by the cached angle.
TEST(BicepsFlexion, CachedDynamicClipStoresTheAngleAndRendersTheSameFrames) {
  const std::string scene = scene_copy("biceps_flexion_dynamic.toml",
                                       {{"duration = 2.0", "duration = 0.9"}, {"fps = 30.0", "fps = 10.0"}}, "dyn_short");
  const std::string cache = temp("dyn_short") + ".cache", csv = temp("dyn_short") + ".csv";
  const auto sim = run_myofem("simulate '" + scene + "' --cache '" + cache + "' --csv '" + csv + "'", ::testing::TempDir());
  ASSERT_EQ(sim.exit_code, 0) << sim.err;

  // the layout of io/trajectory_cache.hpp: J = 2 values after each record's fiber forces
  const std::string bytes = read_text(cache);
  ASSERT_GE(bytes.size(), 80u);
  EXPECT_EQ(little_endian<std::uint32_t>(bytes, 8), 2u);
  const std::uint64_t nodes = little_endian<std::uint32_t>(bytes, 56), fibers = little_endian<std::uint32_t>(bytes, 68);
  const std::uint64_t frames = little_endian<std::uint32_t>(bytes, 72), joint = little_endian<std::uint32_t>(bytes, 76);
  ASSERT_EQ(frames, 10u);
  ASSERT_EQ(joint, 2u);
  const std::uint64_t record = 8 * (1 + 9 * nodes + fibers + joint), records = 80 + 8 * frames;
  ASSERT_EQ(bytes.size(), records + frames * record);
  auto angle_at = [&](std::uint64_t k) { return little_endian<double>(bytes, records + k * record + record - 16); };
  auto rate_at = [&](std::uint64_t k) { return little_endian<double>(bytes, records + k * record + record - 8); };
  EXPECT_EQ(angle_at(0), 0.0);
  EXPECT_EQ(rate_at(0), 0.0);
  std::string header;
  const auto rows = read_numeric_csv(csv, header);
  const int angle_column = column(header, "elbow_angle_deg");
  ASSERT_GE(angle_column, 0);
  ASSERT_GE(rows.size(), 3u);
  const double last_deg = rows.back()[angle_column], before_deg = rows[rows.size() - 2][angle_column];
  const double rate_deg = (last_deg - before_deg) / (rows.back()[0] - rows[rows.size() - 2][0]);  // backward difference
  const double cached_deg = angle_at(frames - 1) * 180.0 / M_PI, cached_rate_deg = rate_at(frames - 1) * 180.0 / M_PI;
  std::printf("dynamic cache: elbow at 0.9 s %.4f deg (csv %.4f), rate %.3f deg/s (csv backward difference %.3f)\n",
              cached_deg, last_deg, cached_rate_deg, rate_deg);
  EXPECT_GT(cached_deg, 2.0) << "the forearm moves in the clip";
  EXPECT_NEAR(cached_deg, last_deg, 1e-2);
  EXPECT_NEAR(cached_rate_deg, rate_deg, 0.1 * std::abs(rate_deg) + 0.5);

  const std::string direct = temp("dyn_direct"), cached = temp("dyn_cached");
  const auto r = run_myofem("render '" + scene + "' --size 96x54 -o '" + direct + "'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string range : {"0:4", "4:10"}) {
    const auto p = run_myofem("render '" + scene + "' --from-cache '" + cache + "' --frames " + range + " --size 96x54 -o '" +
                                  cached + "'",
                              ::testing::TempDir());
    ASSERT_EQ(p.exit_code, 0) << range << ": " << p.err;
  }
  for (int f = 0; f < 10; ++f) {
    const std::string a = read_text(direct + frame_name(f)), b = read_text(cached + frame_name(f));
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, b) << "frame " << f;
  }
  EXPECT_NE(read_text(direct + frame_name(0)), read_text(direct + frame_name(9)));

  // the fingerprint covers the [joint]: a heavier hand makes another clip
  const std::string heavier = scene_copy(
      "biceps_flexion_dynamic.toml",
      {{"duration = 2.0", "duration = 0.9"}, {"fps = 30.0", "fps = 10.0"}, {"hand_mass = 1000.0", "hand_mass = 1200.0"}},
      "dyn_heavier");
  const auto refused = run_myofem("render '" + heavier + "' --from-cache '" + cache + "' --frames 0:1 --size 32x18 -o '" +
                                      temp("dyn_refused") + "'",
                                  ::testing::TempDir());
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("fingerprint"), std::string::npos) << refused.err;

  // export: the hand (the last surface) at the last frame is its rest pose
  // (frame 0, angle 0) turned about the elbow (origin, +z) by the cached angle
  const std::string pc2 = temp("dyn_short") + ".pc2";
  const auto e = run_myofem("export '" + scene + "' --from-cache '" + cache + "' --pc2 '" + pc2 + "'", ::testing::TempDir());
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const std::string points = read_text(pc2);
  ASSERT_GE(points.size(), 32u);
  const std::uint64_t count = little_endian<std::int32_t>(points, 16), samples = little_endian<std::int32_t>(points, 28);
  ASSERT_EQ(samples, frames);
  ASSERT_EQ(points.size(), 32 + 12 * count * samples);
  const double theta = angle_at(frames - 1), c = std::cos(theta), s = std::sin(theta);
  for (const std::uint64_t v : {count - 1, count - 100}) {
    const std::size_t rest = 32 + 12 * v, last = 32 + 12 * (count * (frames - 1) + v);
    const double x = little_endian<float>(points, rest), y = little_endian<float>(points, rest + 4);
    EXPECT_NEAR(little_endian<float>(points, last), c * x - s * y, 1e-3) << v;
    EXPECT_NEAR(little_endian<float>(points, last + 4), s * x + c * y, 1e-3) << v;
    EXPECT_NEAR(little_endian<float>(points, last + 8), little_endian<float>(points, rest + 8), 1e-4) << v;
  }
}
