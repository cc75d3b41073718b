// Scene loading: the DESIGN.md keys are read with their units and checked;
// an unknown key, a wrong type or an out-of-range value is an InputError that
// names the scene file and the line.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scene/scene.hpp"
#include "scene/scene_fingerprint.hpp"
#include "util/errors.hpp"

using namespace myofem;

namespace {

std::string write_scene(const std::string& name, const std::string& text) {
  // one file per test: ctest runs the tests of this binary in parallel
  const std::string path = ::testing::TempDir() + "/" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

const char* box_scene = R"([mesh]
generator = "box"
size = [1.0, 2.0, 6.0]
divisions = [1, 2, 4]
[material]
model = "linear"
youngs_modulus = 1000.0
poisson_ratio = 0.49
density = 1.04
[gravity]
acceleration = [0.0, 0.0, -980.0]
[[fixed]]
nset = "zmin"
[[nodal_load]]
nset = "ZMAX"
force = [0.0, 0.0, -10]
[damping]
mass = 0.5
stiffness = 0.01
[simulation]
duration = 2.0
output_interval = 0.01
rtol = 1e-6
atol = 1e-8
)";

/// Loads `text` expecting an InputError; returns its line.
int error_line(const std::string& text, const std::string& expected_words) {
  const std::string path = write_scene("bad.toml", text);
  try {
    scene::load_scene(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    EXPECT_NE(std::string(e.what()).find(expected_words), std::string::npos) << e.what();
    return e.where().line;
  }
  ADD_FAILURE() << "no error for scene containing: " << expected_words;
  return -1;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

}  // namespace

TEST(Scene, ReadsEveryDesignKey) {
  const scene::Scene s = scene::load_scene(write_scene("ok.toml", box_scene));
  EXPECT_EQ(s.mesh.num_elements(), 8);
  EXPECT_DOUBLE_EQ(s.material.youngs_modulus, 1000.0);
  EXPECT_DOUBLE_EQ(s.material.poisson_ratio, 0.49);
  EXPECT_DOUBLE_EQ(s.gravity.z(), -980.0);
  ASSERT_EQ(s.fixed.size(), 1u);
  EXPECT_EQ(s.fixed_dofs().size(), 3 * s.mesh.node_sets.at("ZMIN").size());
  EXPECT_DOUBLE_EQ(s.nodal_force().sum(), -10.0 * s.mesh.node_sets.at("ZMAX").size());
  EXPECT_DOUBLE_EQ(s.damping.mass, 0.5);
  EXPECT_DOUBLE_EQ(s.simulation.duration, 2.0);
  EXPECT_DOUBLE_EQ(s.simulation.integrator.atol, 1e-8);
}

TEST(Scene, UnknownKeyNamesKeyAndLine) {
  EXPECT_EQ(error_line(replace(box_scene, "density = 1.04", "density = 1.04\ndensty = 2"), "densty"), 10);
  EXPECT_EQ(error_line(std::string(box_scene) + "[kamera]\nfov = 3\n", "kamera"), 25);
}

TEST(Scene, ValuesAreChecked) {
  EXPECT_EQ(error_line(replace(box_scene, "0.49", "0.5"), "poisson_ratio"), 8);
  EXPECT_EQ(error_line(replace(box_scene, "1000.0", "-3.0"), "youngs_modulus"), 7);
  EXPECT_EQ(error_line(replace(box_scene, "1.04", "0"), "density"), 9);
  EXPECT_EQ(error_line(replace(box_scene, "1.04", "\"heavy\""), "must be a number"), 9);
  EXPECT_EQ(error_line(replace(box_scene, "\"zmin\"", "\"NOPE\""), "unknown node set 'NOPE'"), 13);
  EXPECT_EQ(error_line(replace(box_scene, "[0.0, 0.0, -980.0]", "[0.0, -980.0]"), "3 numbers"), 11);
  EXPECT_EQ(error_line(replace(box_scene, "\"linear\"", "\"rubber\""), "rubber"), 6);
  EXPECT_EQ(error_line(replace(box_scene, "divisions = [1, 2, 4]", "divisions = [1, 2.5, 4]"), "divisions"), 4);
  EXPECT_EQ(error_line(replace(box_scene, "rtol = 1e-6", "rtol = 2.0"), "rtol: must be below 1"), 23);
  // a 0-255 colour would draw white
  EXPECT_EQ(error_line(std::string(box_scene) + "[render]\nfps = 30.0\nground_color = [200, 180, 160]\n",
                       "[render] ground_color: must be three numbers in [0, 1]"),
            27);
  EXPECT_EQ(error_line(std::string(box_scene) + "[[light]]\nintensity = -1.0\n", "intensity: must be >= 0"), 26);
  // each count allowed, but a billion bricks in all could not be allocated
  EXPECT_EQ(error_line(replace(box_scene, "divisions = [1, 2, 4]", "divisions = [1000, 1000, 1000]"),
                       "1000000000 bricks in all; at most 200000"),
            4);
}

// [reduction] is read after [simulation], whose linear solver it checks,
// wherever the two tables stand in the file
TEST(Scene, AReductionChecksTheSimulationsLinearSolver) {
  const scene::Scene s = scene::load_scene(write_scene("reduced.toml", std::string(box_scene) + "[reduction]\nmodes = 5\n"));
  ASSERT_TRUE(s.reduction);
  EXPECT_EQ(s.reduction->modes, 5);
  EXPECT_FALSE(scene::load_scene(write_scene("full.toml", box_scene)).reduction);
  EXPECT_EQ(error_line("[reduction]\nmodes = 5\n" + replace(box_scene, "rtol = 1e-6", "linear_solver = \"klu\""),
                       "[reduction]: [simulation] linear_solver = \"klu\" does not apply"),
            1);
}

// a training run may cover the clip, not more
TEST(Scene, AReductionsTrainingRunEndsWithinTheClip) {
  const scene::Scene s =
      scene::load_scene(write_scene("trained.toml", std::string(box_scene) + "[reduction]\nmodes = 5\ntraining_duration = 2.0\n"));
  ASSERT_TRUE(s.reduction);
  EXPECT_EQ(s.reduction->training_duration, 2.0);
  EXPECT_EQ(error_line(std::string(box_scene) + "[reduction]\nmodes = 5\ntraining_duration = 2.5\n",
                       "[reduction] training_duration: is longer than the clip: [simulation] duration is 2 s"),
            27);
}

// CVODE's order cap and BDF stability limit detection, for lightly damped
// scenes at loose tolerances (the frog clip at rtol 3e-2 stalls at order 5
// and completes with max_order = 2)
TEST(Scene, OrderAndStabilityLimitDetection) {
  const scene::Scene defaults = scene::load_scene(write_scene("defaults.toml", box_scene));
  EXPECT_EQ(defaults.simulation.integrator.max_order, 0);
  EXPECT_FALSE(defaults.simulation.integrator.stability_limit_detection);
  const scene::Scene s = scene::load_scene(
      write_scene("ok.toml", replace(box_scene, "rtol = 1e-6", "rtol = 1e-6\nmax_order = 2\nstability_limit_detection = true")));
  EXPECT_EQ(s.simulation.integrator.max_order, 2);
  EXPECT_TRUE(s.simulation.integrator.stability_limit_detection);
  const scene::Scene adams =
      scene::load_scene(write_scene("adams.toml", replace(box_scene, "rtol = 1e-6", "rtol = 1e-6\nmethod = \"adams\"\nmax_order = 12")));
  EXPECT_EQ(adams.simulation.integrator.max_order, 12);
  EXPECT_EQ(error_line(replace(box_scene, "rtol = 1e-6", "rtol = 1e-6\nmax_order = 6"), "max_order: must be a whole number from 1 to 5 for bdf"), 24);
  EXPECT_EQ(error_line(replace(box_scene, "rtol = 1e-6", "rtol = 1e-6\nmax_order = 0"), "max_order"), 24);
  EXPECT_EQ(error_line(replace(box_scene, "rtol = 1e-6", "rtol = 1e-6\nmethod = \"adams\"\nstability_limit_detection = true"),
                       "stability_limit_detection: applies to method = \"bdf\" only"),
            25);
  EXPECT_EQ(error_line(replace(box_scene, "rtol = 1e-6", "rtol = 1e-6\nstability_limit_detection = 1"), "stability_limit_detection"), 24);
}

// The order settings change the trajectory, so a cache of one is not another's
TEST(Scene, OrderSettingsEnterTheTrajectoryFingerprint) {
  const auto fingerprint = [](const std::string& name, const std::string& text) {
    return scene::trajectory_fingerprint(scene::load_scene(write_scene(name, text)));
  };
  const auto plain = fingerprint("plain.toml", box_scene);
  const auto order2 = fingerprint("order2.toml", replace(box_scene, "rtol = 1e-6", "rtol = 1e-6\nmax_order = 2"));
  const auto order3 = fingerprint("order3.toml", replace(box_scene, "rtol = 1e-6", "rtol = 1e-6\nmax_order = 3"));
  const auto detection =
      fingerprint("stald.toml", replace(box_scene, "rtol = 1e-6", "rtol = 1e-6\nstability_limit_detection = true"));
  EXPECT_NE(plain, order2);
  EXPECT_NE(order2, order3);
  EXPECT_NE(plain, detection);
  // the defaults written out are the scene without them
  EXPECT_EQ(plain, fingerprint("off.toml", replace(box_scene, "rtol = 1e-6", "rtol = 1e-6\nstability_limit_detection = false")));
}

TEST(Scene, SyntaxErrorsCarryTheirLine) {
  EXPECT_EQ(error_line(replace(box_scene, "youngs_modulus = 1000.0", "youngs_modulus = 1000.0x"), ""), 7);
}

TEST(Scene, MeshFileIsRelativeToTheScene) {
  const std::string path = write_scene("rel.toml", replace(box_scene, "generator = \"box\"\nsize = [1.0, 2.0, 6.0]\ndivisions = [1, 2, 4]",
                                                            "file = \"no_such_mesh.inp\""));
  try {
    scene::load_scene(path);
    FAIL() << "missing mesh accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_mesh.inp"), std::string::npos);
    EXPECT_EQ(e.where().line, 2);
  }
}

TEST(Scene, FiberForceSplitKey) {
  const std::string muscle = std::string(box_scene) + "[muscle]\nmax_isometric_force = 2.77e5\n";
  EXPECT_EQ(scene::load_scene(write_scene("default.toml", muscle)).muscle->fiber_force_split, scene::FiberForceSplit::series);
  const std::pair<const char*, scene::FiberForceSplit> known[] = {{"series", scene::FiberForceSplit::series},
                                                             {"cross_section", scene::FiberForceSplit::cross_section},
                                                             {"paper", scene::FiberForceSplit::paper}};
  for (const auto& [name, split] : known) {
    const auto s = scene::load_scene(write_scene("split.toml", muscle + "fiber_force_split = \"" + name + "\"\n"));
    EXPECT_EQ(s.muscle->fiber_force_split, split) << name;
  }
  // line 27: after the 24 lines of box_scene and the two [muscle] lines
  EXPECT_EQ(error_line(muscle + "fiber_force_split = \"local\"\n", "\"series\", \"cross_section\" or \"paper\""), 27);
}
