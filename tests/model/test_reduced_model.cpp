// Reduced dynamics of a scene ([reduction], model/reduced_model.hpp) against
// the full model it reduces: the static corrections make the reduced
// equilibrium under gravity and under full activation the full one (the
// static solver's) to 1e-8; the reduced frog sag clip stays within the
// visual error (1.5e-3 of the muscle's length) of the full model at
// r = 30 modes. (The settings' reader: tests/scene/test_read_reduction.cpp.)

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "model/dynamics.hpp"
#include "frog_sag_scene.hpp"
#include "model/model.hpp"
#include "model/reduced_model.hpp"
#include "model/static_equilibrium.hpp"
#include "scene/scene.hpp"

using namespace myofem;

namespace {

using testing_support::write_scene;

std::string frog_sag(const std::string& simulation, const std::string& reduction) {
  return testing_support::frog_sag("linear", simulation, reduction);
}

/// Displacements (full, all nodes) at the outputs of the scene's dynamics.
std::vector<Eigen::VectorXd> simulate(const scene::Scene& scene, const model::Model& model,
                                      const model::Dynamics& dynamics) {
  std::vector<Eigen::VectorXd> out;
  dynamics.integrate(scene.simulation.integrator, scene.simulation.duration,
                     scene.simulation.output_interval,
                     [&](double, const Eigen::VectorXd& u, const Eigen::VectorXd&) {
                       out.push_back(model.body->dofs().expand(dynamics.muscle_part(u)));
                     });
  return out;
}

double largest_nodal_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double largest = 0.0;
  for (Eigen::Index i = 0; i < a.size() / 3; ++i) largest = std::max(largest, (a - b).segment<3>(3 * i).norm());
  return largest;
}

}  // namespace

TEST(ReducedModel, StaticCorrectionsGiveTheStaticEquilibriumUnderGravityAndFullActivation) {
  for (bool corrections : {true, false}) {
    const scene::Scene scene = scene::load_scene(write_scene(
        "frog.toml", frog_sag("duration = 3.0", std::string("[reduction]\nmodes = 30\ncorrections = ") +
                                                    (corrections ? "true" : "false") + "\n")));
    const model::Model model = model::build_model(scene, scene.simulation.duration);
    const model::Dynamics dynamics(model);
    const model::ReducedModel& reduced = *dynamics.reduced();
    for (double activation : {0.0, 1.0}) {
      const Eigen::VectorXd expected = model::static_equilibrium(model, activation);
      const model::MuscleSystem system = model.system_with_activation(activation);
      const double scale = std::max(1.0, model.max_isometric_force);
      const Eigen::VectorXd found = model::reduced_equilibrium(system, &system, reduced.basis(),
                                                               Eigen::VectorXd::Zero(system.size()), scale);
      const double error = (found - expected).lpNorm<Eigen::Infinity>() / expected.lpNorm<Eigen::Infinity>();
      if (corrections) {
        EXPECT_LT(error, 1e-8) << "activation " << activation;
      } else {
        EXPECT_GT(error, 1e-4) << "activation " << activation;  // modes alone miss them
      }
    }
    if (corrections) {
      EXPECT_GT(reduced.summary().num_refinements, 0);
    }
  }
}

// the test: the reduced frog sag within 1.5e-3 of its length of the full one at r = 30
TEST(ReducedModel, ReducedFrogSagStaysWithinTheVisualErrorOfTheFullModel) {
  const std::string simulation = "duration = 3.0\noutput_interval = 0.01\n";
  const scene::Scene full_scene =
      scene::load_scene(write_scene("full.toml", frog_sag(simulation + "rtol = 1e-8\natol = 1e-9\n", "")));
  const scene::Scene reduced_scene = scene::load_scene(
      write_scene("reduced.toml", frog_sag(simulation + "rtol = 1e-5\natol = 1e-6\n", "[reduction]\nmodes = 30\n")));
  const model::Model full_model = model::build_model(full_scene, 3.0), reduced_model = model::build_model(reduced_scene, 3.0);
  const model::Dynamics full_dynamics(full_model), reduced_dynamics(reduced_model);
  const auto full = simulate(full_scene, full_model, full_dynamics);
  const auto reduced = simulate(reduced_scene, reduced_model, reduced_dynamics);
  ASSERT_EQ(full.size(), reduced.size());
  double error = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < full.size(); ++k) {
    error = std::max(error, largest_nodal_difference(full[k], reduced[k]));
    largest = std::max(largest, full[k].lpNorm<Eigen::Infinity>());
  }
  const double rest_length = 6.0;
  EXPECT_GT(largest, 1.0);  // cm: it sags and rings
  EXPECT_LT(error / rest_length, 1.5e-3);
  std::printf("[ reduced  ] r = %d: largest nodal error %.3g cm = %.3g of the rest length\n",
              reduced_dynamics.reduced()->summary().size, error, error / rest_length);
}
