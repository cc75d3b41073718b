// Scenes of several muscles, loaded and built as `simulate` and `render`
// build them (load_scene, build_model, MusclesDynamics), against references
// that do not share the multi-muscle code: the same muscle as a scene of its
// own, the same scene with its muscles in the other order, geometry.
//  - Two muscles crossing under gravity: with [muscle_contact] the upper
//    rests on the lower (within margin + 0.05 cm); without, it sags through
//    by more than a centimetre. The contact forces sum to zero.
//  - Two muscles far apart, one active, one passive: each follows the
//    trajectory it has alone.
//  - The muscles written in the other order: the same trajectories.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "model/model.hpp"
#include "model/muscle_trajectory.hpp"
#include "model/muscles_dynamics.hpp"
#include "model/muscles_equilibrium.hpp"
#include "model/static_equilibrium.hpp"
#include "scene/scene.hpp"

using namespace myofem;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string write_scene(const std::string& tag, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + tag + "_" +
                           std::to_string(::getpid()) + ".toml";
  std::ofstream(path) << text;
  return path;
}

/// `text` without the table [name] (up to the next table).
std::string without_table(const std::string& text, const std::string& name) {
  const std::size_t start = text.find("\n[" + name + "]");
  if (start == std::string::npos) return text;
  const std::size_t end = text.find("\n[", start + 1);
  return text.substr(0, start) + (end == std::string::npos ? "" : text.substr(end));
}

/// Every output's full displacement of the scene's mesh (all its nodes), by time.
struct Trajectory {
  std::vector<double> times;
  std::vector<Eigen::VectorXd> displacements;
  double deepest = 0.0;          ///< muscle_penetration_cm at worst
  double worst_balance = 0.0;    ///< |sum f| / sum |f| of the contact forces at worst
  int touching = 0;              ///< outputs with contact forces
};

Trajectory simulate(const scene::Scene& scene) {
  const model::Model model = model::build_model(scene, scene.simulation.duration);
  Trajectory run;
  auto record = [&](double t, const Eigen::VectorXd& u) {
    run.times.push_back(t);
    run.displacements.push_back(u);
  };
  if (!model.has_muscles()) {
    const model::MuscleSystem system = model.system();
    model::integrate_trajectory(system, scene.simulation.integrator, scene.simulation.duration,
                                scene.simulation.output_interval,
                                [&](double t, const Eigen::VectorXd& u, const Eigen::VectorXd&) { record(t, system.full(u)); });
    return run;
  }
  const model::MusclesDynamics dynamics(model);
  dynamics.integrate(scene.simulation.integrator, scene.simulation.duration, scene.simulation.output_interval,
                     [&](double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
                       record(t, dynamics.full(u));
                       run.deepest = std::max(run.deepest, dynamics.penetration(u));
                       if (!dynamics.system().contact()) return;
                       const Eigen::VectorXd f = dynamics.system().contact_forces(u, v);
                       Eigen::Vector3d total = Eigen::Vector3d::Zero();
                       double magnitude = 0.0;
                       for (Eigen::Index n = 0; n < f.size() / 3; ++n) {
                         total += f.segment<3>(3 * n);
                         magnitude += f.segment<3>(3 * n).norm();
                       }
                       if (magnitude > 0.0) {
                         ++run.touching;
                         run.worst_balance = std::max(run.worst_balance, total.norm() / magnitude);
                       }
                     });
  return run;
}

/// Muscle `name`'s part of a full displacement of `scene`'s mesh.
Eigen::VectorXd part(const scene::Scene& scene, const std::string& name, const Eigen::VectorXd& full) {
  const scene::MuscleEntry& m = scene.muscles[scene.find_muscle(name)];
  return full.segment(3 * m.first_node, m.mesh.num_dofs());
}

/// The gap between the upper bar's underside and the lower's top where they
/// cross, cm, at output k: the upper's lowest point over the lower (|y| <= 0.5
/// at rest) less the lower's highest under the upper (|x| <= 0.5); negative
/// where it has passed into it.
double crossing_gap(const scene::Scene& scene, const Trajectory& run, std::size_t k) {
  double upper_bottom = 1e300, lower_top = -1e300;
  const int first_upper = scene.muscles[scene.find_muscle("upper")].first_node;
  for (int n = 0; n < scene.mesh.num_nodes(); ++n) {
    const Eigen::Vector3d rest = scene.mesh.nodes.row(n).transpose();
    const double z = rest.z() + run.displacements[k][3 * n + 2];
    if (n >= first_upper && std::abs(rest.y()) <= 0.5 + 1e-9) upper_bottom = std::min(upper_bottom, z);
    if (n < first_upper && std::abs(rest.x()) <= 0.5 + 1e-9) lower_top = std::max(lower_top, z);
  }
  return upper_bottom - lower_top;
}

const std::string crossing_path = std::string(MYOFEM_SOURCE_DIR) + "/scenes/two_muscles_crossing.toml";

}  // namespace

TEST(MusclesScene, TheUpperOfTwoCrossingMusclesRestsOnTheLowerOnlyWithContact) {
  const std::string text = read_text(crossing_path);
  // before the upper is activated (t = 0.6 s)
  const std::string relaxed = text.substr(0, text.find("[simulation]")) + "[simulation]\nduration = 0.5\n"
                              "output_interval = 0.02\nrtol = 1e-5\natol = 1e-7\n";
  const scene::Scene with = scene::load_scene(write_scene("with", relaxed));
  const scene::Scene without = scene::load_scene(write_scene("without", without_table(relaxed, "muscle_contact")));
  ASSERT_TRUE(with.muscle_contact);
  ASSERT_FALSE(without.muscle_contact);
  const Trajectory on = simulate(with), off = simulate(without);
  const double margin = with.muscle_contact->law.margin;
  const double gap_on = crossing_gap(with, on, on.times.size() - 1), gap_off = crossing_gap(without, off, off.times.size() - 1);
  std::printf("at %.2f s the upper's underside is %.4f cm above the lower with contact (margin %.2f cm), %.3f cm "
              "without; deepest penetration %.4f cm; contact at %d outputs, |sum f| / sum |f| at worst %.1e\n",
              on.times.back(), gap_on, margin, gap_off, on.deepest, on.touching, on.worst_balance);
  EXPECT_GT(gap_on, -0.05);
  EXPECT_LT(gap_on, margin + 0.05);
  EXPECT_LT(on.deepest, 0.05);
  EXPECT_LT(gap_off, -1.0);
  // Newton's third law: what one muscle feels the other feels back
  EXPECT_GT(on.touching, 5);
  EXPECT_LT(on.worst_balance, 1e-12);
}

namespace {

const std::string bar_mesh = "generator = \"box\"\nsize = [1.0, 1.0, 4.0]\ndivisions = [1, 1, 2]\n";
const std::string bar_material = "model = \"neo_hookean\"\nyoungs_modulus = 3e4\npoisson_ratio = 0.45\ndensity = 1.04\n";
const std::string bar_fibers = "max_isometric_force = 1e5\nforce_velocity = false\n"
                               "activation = [[0.0, 0.0], [0.1, 1.0]]\n";
const std::string common = "[gravity]\nacceleration = [0.0, -980.0, 0.0]\n[damping]\nmass = 5.0\nstiffness = 1e-3\n"
                           "[simulation]\nduration = 0.4\noutput_interval = 0.05\nrtol = 1e-7\natol = 1e-9\n";

/// A bar held at ZMIN, fibers along it (active or passive), at x = offset.
std::string bar_alone(double offset, bool active) {
  return "[mesh]\n" + bar_mesh + "origin = [" + std::to_string(offset) + ", -0.5, 0.0]\n[material]\n" + bar_material +
         "[muscle]\n" + bar_fibers.substr(0, bar_fibers.find("activation")) +
         (active ? "activation = [[0.0, 0.0], [0.1, 1.0]]\n" : "activation = [[0.0, 0.0]]\n") +
         "[[fixed]]\nnset = \"ZMIN\"\n" + common;
}

std::string bar_entry(const std::string& name, double offset, bool active) {
  return "[[muscles]]\nname = \"" + name + "\"\n[muscles.mesh]\n" + bar_mesh + "origin = [" + std::to_string(offset) +
         ", -0.5, 0.0]\n[muscles.material]\n" + bar_material + "[muscles.fibers]\n" +
         bar_fibers.substr(0, bar_fibers.find("activation")) +
         (active ? "activation = [[0.0, 0.0], [0.1, 1.0]]\n" : "activation = [[0.0, 0.0]]\n");
}

std::string two_bars(bool active_first) {
  const std::string a = bar_entry("active", 0.0, true), p = bar_entry("passive", 10.0, false);
  return (active_first ? a + p : p + a) + "[[fixed]]\nmuscle = \"active\"\nnset = \"ZMIN\"\n[[fixed]]\nmuscle = "
                                          "\"passive\"\nnset = \"ZMIN\"\n[muscle_contact]\nstiffness = 1e6\n" + common;
}

double max_abs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

}  // namespace

TEST(MusclesScene, UncoupledMusclesFollowTheirTrajectoriesAlone) {
  const scene::Scene both = scene::load_scene(write_scene("both", two_bars(true)));
  const Trajectory together = simulate(both);
  double worst = 0.0, largest = 0.0;
  for (const auto& [name, offset, active] : {std::tuple{"active", 0.0, true}, std::tuple{"passive", 10.0, false}}) {
    const Trajectory alone = simulate(scene::load_scene(write_scene(name, bar_alone(offset, active))));
    ASSERT_EQ(alone.times.size(), together.times.size());
    for (std::size_t k = 0; k < alone.times.size(); ++k) {
      ASSERT_DOUBLE_EQ(alone.times[k], together.times[k]);
      const Eigen::VectorXd mine = part(both, name, together.displacements[k]);
      worst = std::max(worst, max_abs(mine - alone.displacements[k]));
      largest = std::max(largest, max_abs(alone.displacements[k]));
    }
  }
  std::printf("largest displacement %.4f cm; the muscles together differ from each alone by %.2e cm at worst\n", largest,
              worst);
  EXPECT_GT(largest, 0.05);  // they did move
  EXPECT_LT(worst, 1e-5 * largest + 1e-7);
}

TEST(MusclesScene, MusclesWrittenInTheOtherOrderGiveTheSameTrajectories) {
  const scene::Scene forward = scene::load_scene(write_scene("forward", two_bars(true)));
  const scene::Scene reversed = scene::load_scene(write_scene("reversed", two_bars(false)));
  ASSERT_EQ(forward.muscles.front().name, "active");
  ASSERT_EQ(reversed.muscles.front().name, "passive");
  const Trajectory a = simulate(forward), b = simulate(reversed);
  ASSERT_EQ(a.times.size(), b.times.size());
  double worst = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < a.times.size(); ++k)
    for (const char* name : {"active", "passive"}) {
      worst = std::max(worst, max_abs(part(forward, name, a.displacements[k]) - part(reversed, name, b.displacements[k])));
      largest = std::max(largest, max_abs(part(forward, name, a.displacements[k])));
    }
  std::printf("largest displacement %.4f cm; the two orders differ by %.2e cm at worst\n", largest, worst);
  EXPECT_GT(largest, 0.05);
  EXPECT_LT(worst, 1e-5 * largest + 1e-7);
}

TEST(MusclesScene, UncoupledMusclesStandAsEachDoesAlone) {
  const scene::Scene both = scene::load_scene(write_scene("both", two_bars(true)));
  const model::Model model = model::build_model(both, 0.0);
  const model::MusclesDynamics dynamics(model);
  const Eigen::VectorXd together = dynamics.full(model::muscles_static_equilibrium(model));
  double worst = 0.0, largest = 0.0;
  for (const auto& [name, offset, active] : {std::tuple{"active", 0.0, true}, std::tuple{"passive", 10.0, false}}) {
    const model::Model alone = model::build_model(scene::load_scene(write_scene(name, bar_alone(offset, active))), 0.0);
    const Eigen::VectorXd u = alone.body->dofs().expand(model::static_equilibrium(alone, 0.0));
    worst = std::max(worst, max_abs(part(both, name, together) - u));
    largest = std::max(largest, max_abs(u));
  }
  std::printf("static: largest displacement %.4f cm; together and alone differ by %.2e cm\n", largest, worst);
  EXPECT_GT(largest, 0.01);
  EXPECT_LT(worst, 1e-8 * largest + 1e-10);
}
