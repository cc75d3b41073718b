// Reduced dynamics ([reduction]) in a scene of several muscles
// (model/muscles_reduction.hpp) against the full coupled model: the static
// corrections make the reduced equilibrium under gravity and under full
// activation, with the muscles pressing on each other, the full Newton
// equilibrium (`static`'s) to 1e-8; with every DOF in the basis (r = n) a
// linear two-muscle scene moves as the full model to the integrator's
// tolerance; each muscle's loads and the contact between them give their
// corrections.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "frog_sag_scene.hpp"
#include "model/dynamics.hpp"
#include "model/model.hpp"
#include "model/multi_muscle_split.hpp"
#include "model/muscle_contact_loads.hpp"
#include "model/muscles_equilibrium.hpp"
#include "model/reduced_model.hpp"
#include "scene/scene.hpp"

using namespace myofem;

namespace {

using testing_support::write_scene;

/// Two bars crossing, the upper one over the lower and falling onto it under
/// gravity ([muscle_contact]); the upper has fibers (scenes/two_muscles_crossing.toml, shorter).
std::string crossing(const std::string& material, const std::string& extra) {
  return R"([[muscles]]
name = "lower"
[muscles.mesh]
generator = "box"
size = [6.0, 1.0, 1.0]
divisions = [3, 1, 1]
origin = [-3.0, -0.5, 0.0]
[muscles.material]
model = ")" + material + R"("
youngs_modulus = 2e5
poisson_ratio = 0.45
density = 1.04

[[muscles]]
name = "upper"
[muscles.mesh]
generator = "box"
size = [1.0, 6.0, 1.0]
divisions = [1, 4, 1]
origin = [-0.5, -3.0, 1.3]
[muscles.material]
model = ")" + material + R"("
youngs_modulus = 5e4
poisson_ratio = 0.45
density = 1.04
[muscles.fibers]
max_isometric_force = 2e5
fiber_direction = [0.0, 1.0, 0.0]
force_velocity = false
activation = [[0.0, 0.0], [0.1, 1.0]]

[[fixed]]
muscle = "lower"
nset = "XMIN"
[[fixed]]
muscle = "lower"
nset = "XMAX"
[[fixed]]
muscle = "upper"
nset = "YMIN"

[gravity]
acceleration = [0.0, 0.0, -980.0]

[damping]
mass = 10.0
stiffness = 1e-3

[simulation]
duration = 0.2
output_interval = 0.01
)" + extra;
}

const std::string muscle_contact = "[muscle_contact]\nstiffness = 5e5\nmargin = 0.05\ndamping = 150.0\n";

double relative_error(const Eigen::VectorXd& found, const Eigen::VectorXd& expected) {
  return (found - expected).lpNorm<Eigen::Infinity>() / expected.lpNorm<Eigen::Infinity>();
}

}  // namespace

TEST(MusclesReduction, StaticCorrectionsGiveTheCoupledEquilibriumUnderGravityAndFullActivation) {
  for (bool corrections : {true, false}) {
    const scene::Scene scene = scene::load_scene(write_scene(
        "crossing.toml", crossing("neo_hookean", muscle_contact + "[reduction]\nmodes = 20\ncorrections = " +
                                                     (corrections ? "true" : "false") + "\n")));
    const model::Model model = model::build_model(scene, scene.simulation.duration);
    const model::Dynamics dynamics(model);
    ASSERT_NE(dynamics.reduced(), nullptr);
    const model::ReducedModel& reduced = *dynamics.reduced();
    for (double activation : {0.0, 1.0}) {
      // the full Newton equilibrium (what `static` reports), the upper bar resting on the lower
      const Eigen::VectorXd expected = model::muscles_static_equilibrium(model, activation);
      const model::MultiMuscleSystem system = model.muscles_system_with_activation(activation);
      ASSERT_LT(system.contact()->closest_approach(system.positions(expected), 1.0), 0.05);  // they touch
      const Eigen::VectorXd found =
          model::reduced_equilibrium(system, nullptr, reduced.basis(), Eigen::VectorXd::Zero(system.size()), 2e5);
      {
        Eigen::VectorXd f(system.size()), z = Eigen::VectorXd::Zero(system.size());
        system.force(0.0, found, z, f);
        Eigen::VectorXd g(system.size());
        system.force(0.0, expected, z, g);
        const Eigen::VectorXd coords = reduced.basis().vectors().transpose() * (system.mass() * expected);
        const Eigen::VectorXd back = reduced.basis().vectors() * coords;
        if (false) std::printf("act %g: |f(found)| %.3e |f(expected)| %.3e |expected - P expected| %.3e |found| %.3e\n", activation, f.norm(), g.norm(),
                    (back - expected).norm(), found.norm());
      }
      if (corrections) {
        EXPECT_LT(relative_error(found, expected), 1e-8) << "activation " << activation;
      } else {
        EXPECT_GT(relative_error(found, expected), 1e-4) << "activation " << activation;  // modes alone miss them
      }
    }
    if (corrections) {
      EXPECT_GT(reduced.summary().num_refinements, 0);
    }
  }
}

namespace {

/// Two linear bars side by side, each held at its foot, sagging under gravity; one also pulled by a nodal load.
std::string linear_pair(const std::string& extra) {
  std::string text;
  for (const char* name : {"left", "right"}) {
    text += std::string("[[muscles]]\nname = \"") + name + "\"\n[muscles.mesh]\ngenerator = \"box\"\n"
            "size = [1.0, 1.0, 3.0]\ndivisions = [1, 1, 1]\norigin = [" + (name[0] == 'l' ? "-2.0" : "1.0") +
            ", 0.0, 0.0]\n[muscles.material]\nmodel = \"linear\"\nyoungs_modulus = 1e5\npoisson_ratio = 0.3\n"
            "density = 1.0\n\n[[fixed]]\nmuscle = \"" + name + "\"\nnset = \"ZMIN\"\n\n";
  }
  return text + R"([[nodal_load]]
muscle = "right"
nset = "ZMAX"
force = [300.0, 0.0, 0.0]

[gravity]
acceleration = [0.0, -980.0, 0.0]

[damping]
mass = 2.0

[simulation]
duration = 0.3
output_interval = 0.01
rtol = 1e-9
atol = 1e-11
)" + extra;
}

std::vector<Eigen::VectorXd> outputs(const scene::Scene& scene, const model::Dynamics& dynamics) {
  std::vector<Eigen::VectorXd> out;
  dynamics.integrate(scene.simulation.integrator, scene.simulation.duration, scene.simulation.output_interval,
                     [&](double, const Eigen::VectorXd& u, const Eigen::VectorXd&) { out.push_back(u); });
  return out;
}

}  // namespace

TEST(MusclesReduction, AFullBasisReproducesTheFullLinearModel) {
  const scene::Scene full_scene = scene::load_scene(write_scene("full.toml", linear_pair("")));
  const model::Model full_model = model::build_model(full_scene, full_scene.simulation.duration);
  const model::Dynamics full(full_model);
  const int n = full.system().size();
  const scene::Scene reduced_scene = scene::load_scene(
      write_scene("reduced.toml", linear_pair("[reduction]\nmodes = " + std::to_string(n - 1) + "\n")));
  const model::Model reduced_model = model::build_model(reduced_scene, reduced_scene.simulation.duration);
  const model::Dynamics reduced(reduced_model);
  ASSERT_NE(reduced.reduced(), nullptr);
  // every mode: those no load excites (the bars' symmetric ones) skipped, as they stay at rest
  const model::ReductionSummary& summary = reduced.reduced()->summary();
  // (the eigen-solve's pool holds at most n - 1; the last mode is in the corrections' span or not excited)
  EXPECT_GE(summary.size + summary.num_skipped_modes, n - 1);
  EXPECT_GT(summary.size, n / 3);

  const auto expected = outputs(full_scene, full), found = outputs(reduced_scene, reduced);
  ASSERT_EQ(found.size(), expected.size());
  double error = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    ASSERT_EQ(found[k].size(), n);  // the full state, as downstream reads it
    error = std::max(error, (found[k] - expected[k]).lpNorm<Eigen::Infinity>());
    largest = std::max(largest, expected[k].lpNorm<Eigen::Infinity>());
  }
  EXPECT_GT(largest, 1e-3);  // cm: both bars move
  EXPECT_LT(error, 1e-6 * largest);
}

TEST(MusclesReduction, MuscleContactLoadsPushEachMuscleOffTheOther) {
  const scene::Scene scene = scene::load_scene(write_scene("crossing.toml", crossing("linear", muscle_contact)));
  const model::Model model = model::build_model(scene, scene.simulation.duration);
  const model::MultiMuscleSystem system = model.muscles_system();
  const model::CorrectionLoads loads = model::muscle_contact_loads(system, Eigen::VectorXd::Zero(system.size()));
  ASSERT_EQ(loads.names.size(), 2u);
  EXPECT_EQ(loads.names[0], "muscle contact: 'lower' off 'upper'");
  EXPECT_EQ(loads.names[1], "muscle contact: 'upper' off 'lower'");
  // the bars cross 0.3 cm apart, the upper above: the lower's top nodes are pushed down, the upper's bottom ones up
  for (int which = 0; which < 2; ++which) {
    const Eigen::VectorXd part = system.part(which, loads.loads.col(which));
    const double down = which == 0 ? -1.0 : 1.0;
    double z = 0.0;
    for (Eigen::Index k = 0; k < part.size(); ++k) z += part[k];
    EXPECT_GT(down * z, 0.0) << loads.names[which];
    EXPECT_EQ(system.part(1 - which, loads.loads.col(which)).squaredNorm(), 0.0);  // only the pushed muscle
  }
}

// the crossing clip: the upper bar falls onto the lower and contracts along it, reduced at r = 30 modes
// against the full model at a tight tolerance, within the visual error this contact-heavy scene reaches
TEST(MusclesReduction, TheReducedCrossingClipStaysNearTheFullModel) {
  const std::string tight = "rtol = 1e-8\natol = 1e-10\n", loose = "rtol = 1e-5\natol = 1e-7\n";
  const scene::Scene full_scene =
      scene::load_scene(write_scene("full.toml", crossing("neo_hookean", tight + muscle_contact)));
  const scene::Scene reduced_scene = scene::load_scene(
      write_scene("reduced.toml", crossing("neo_hookean", loose + muscle_contact + "[reduction]\nmodes = 30\n")));
  const model::Model full_model = model::build_model(full_scene, full_scene.simulation.duration);
  const model::Model reduced_model = model::build_model(reduced_scene, reduced_scene.simulation.duration);
  const model::Dynamics full(full_model), reduced(reduced_model);
  const auto expected = outputs(full_scene, full), found = outputs(reduced_scene, reduced);
  ASSERT_EQ(found.size(), expected.size());
  const model::MusclesDynamics& muscles = *full.muscles();
  double error = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const Eigen::VectorXd a = muscles.full(expected[k]), b = muscles.full(found[k]);
    for (Eigen::Index i = 0; i < a.size() / 3; ++i) {
      error = std::max(error, (a - b).segment<3>(3 * i).norm());
      largest = std::max(largest, a.segment<3>(3 * i).norm());
    }
  }
  const double rest_length = 6.0;  // cm, each bar
  EXPECT_GT(largest, 1.0);  // cm: the upper bar falls onto the lower and contracts
  EXPECT_LT(error / rest_length, 4e-2);  // 3.0e-2 measured: the contraction in contact, as README says
  std::printf("[ reduced  ] r = %d: largest nodal error %.3g cm = %.3g of the rest length\n",
              reduced.reduced()->summary().size, error, error / rest_length);
}

// the split the reduced model projects: f_0 - K_0 u - C_0 v + g(u, v) is the system's force, and
// K_0 + dg, C_0 + dg' its tangents, with the muscles pressing on each other
TEST(MusclesReduction, TheSplitAddsUpToTheSystemsForceAndTangents) {
  for (const char* material : {"linear", "neo_hookean"}) {
    const scene::Scene scene = scene::load_scene(write_scene("crossing.toml", crossing(material, muscle_contact)));
    const model::Model model = model::build_model(scene, scene.simulation.duration);
    const model::MultiMuscleSystem system = model.muscles_system_with_activation(0.5);
    const model::MultiMuscleSplit split(system);
    const Eigen::VectorXd u = model::muscles_static_equilibrium(model, 0.5);
    ASSERT_LT(system.contact()->closest_approach(system.positions(u), 1.0), 0.05);  // in contact
    const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(system.size(), -1.0, 1.0);
    Eigen::VectorXd expected(system.size()), remainder;
    system.force(0.0, u, v, expected);
    split.remainder_force(0.0, u, v, remainder);
    const Eigen::VectorXd found =
        split.constant_force() - split.linear_stiffness() * u - split.linear_damping() * v + remainder;
    EXPECT_LT((found - expected).norm(), 1e-10 * expected.norm()) << material;
    EXPECT_EQ(std::string(material) == "linear", split.linear_stiffness().nonZeros() > 0);

    solve::SparseMatrix k, c, gk, gc;
    system.tangents(0.0, u, v, k, c);
    split.remainder_tangents(0.0, u, v, gk, gc);
    const Eigen::MatrixXd k_found = Eigen::MatrixXd(split.linear_stiffness()) + Eigen::MatrixXd(gk);
    const Eigen::MatrixXd c_found = Eigen::MatrixXd(split.linear_damping()) + Eigen::MatrixXd(gc);
    EXPECT_LT((k_found - Eigen::MatrixXd(k)).norm(), 1e-10 * Eigen::MatrixXd(k).norm()) << material;
    EXPECT_LT((c_found - Eigen::MatrixXd(c)).norm(), 1e-10 * Eigen::MatrixXd(c).norm()) << material;
    // again: the pattern kept, the values rewritten
    const Eigen::Index entries = gk.nonZeros();
    split.remainder_tangents(0.0, u, v, gk, gc);
    EXPECT_EQ(gk.nonZeros(), entries);
    EXPECT_LT((Eigen::MatrixXd(split.linear_stiffness()) + Eigen::MatrixXd(gk) - Eigen::MatrixXd(k)).norm(),
              1e-10 * Eigen::MatrixXd(k).norm());
  }
}
