// [reduction] training_duration (model/training_basis.hpp): the POD of a
// short full-model run joins the basis. On the frog sag's physics in 2 x 2 x 8
// bricks, where the fibers' one-sided passive force defeats modes and static
// corrections (9.4e-3 of the length off the full model over 0.2 s at
// modes = 30), the basis holds its training states and the reduced clip
// stays within the visual error (1.5e-3 of the length) over the window the
// training covered, against the full model run here.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "frog_sag_scene.hpp"
#include "model/dynamics.hpp"
#include "model/model.hpp"
#include "model/reduced_model.hpp"
#include "model/training_basis.hpp"
#include "scene/scene.hpp"

using namespace myofem;

namespace {

/// The frog sag in 2 x 2 x 8 bricks over 0.2 s (a cross-section of fibers, as the refined frog's).
std::string frog_2x2x8(const std::string& simulation, const std::string& reduction) {
  std::string text = testing_support::frog_sag("linear", "duration = 0.2\noutput_interval = 0.01\n" + simulation,
                                               reduction);
  const std::string coarse = "divisions = [1, 1, 4]";
  text.replace(text.find(coarse), coarse.size(), "divisions = [2, 2, 8]");
  return text;
}

std::vector<Eigen::VectorXd> clip(const scene::Scene& scene, const model::Model& model, const model::Dynamics& dynamics) {
  std::vector<Eigen::VectorXd> out;
  dynamics.integrate(scene.simulation.integrator, scene.simulation.duration, scene.simulation.output_interval,
                     [&](double, const Eigen::VectorXd& u, const Eigen::VectorXd&) {
                       out.push_back(model.body->dofs().expand(dynamics.muscle_part(u)));
                     });
  return out;
}

/// The largest nodal displacement difference over the clip, cm.
double largest_nodal_error(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  EXPECT_EQ(a.size(), b.size());
  double largest = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    for (Eigen::Index i = 0; i < a[k].size() / 3; ++i)
      largest = std::max(largest, (a[k] - b[k]).segment<3>(3 * i).norm());
  return largest;
}

struct Reduced {
  scene::Scene scene;
  model::Model model;
  std::unique_ptr<model::Dynamics> dynamics;
  explicit Reduced(const std::string& reduction)
      : scene(scene::load_scene(testing_support::write_scene(
            "reduced.toml", frog_2x2x8("rtol = 1e-5\natol = 1e-6\n", "[reduction]\nmodes = 30\n" + reduction)))),
        model(model::build_model(scene, scene.simulation.duration)),
        dynamics(std::make_unique<model::Dynamics>(model)) {}
};

}  // namespace

TEST(TrainingBasis, HoldsItsTrainingStatesToThePodTolerance) {
  const Reduced trained("training_duration = 0.2\n");
  const Reduced plain("");
  const model::TrainingSettings settings = model::training_settings(*trained.model.reduction);
  EXPECT_EQ(settings.snapshots, 50);
  EXPECT_DOUBLE_EQ(settings.tolerance, 1e-4);
  // the same run again (deterministic): the states the basis was trained on
  const Eigen::MatrixXd states = model::training_snapshots(trained.model, trained.dynamics->system(), settings);
  ASSERT_EQ(states.cols(), 50);
  const solve::SparseMatrix& mass = trained.dynamics->system().mass();
  const auto residual = [&](const solve::ReducedBasis& basis) {
    const Eigen::MatrixXd left = states - basis.vectors() * (basis.set.mass_vectors.transpose() * states);
    return std::sqrt((left.transpose() * mass * left).trace());
  };
  const double scale = std::sqrt((states.transpose() * mass * states).trace());
  const int gained = trained.dynamics->reduced()->summary().num_training;
  EXPECT_EQ(trained.dynamics->reduced()->basis().size(), plain.dynamics->reduced()->basis().size() + gained);
  EXPECT_GT(gained, 5);
  // at most the dropped singular values (each under 1e-4 of the largest), against what the plain basis misses
  const double trained_residual = residual(trained.dynamics->reduced()->basis()) / scale;
  const double plain_residual = residual(plain.dynamics->reduced()->basis()) / scale;
  std::printf("[ training ] the training states' residual: %.3g (trained, %d vectors more), %.3g (plain)\n",
              trained_residual, gained, plain_residual);
  EXPECT_LT(trained_residual, std::sqrt(50.0) * 1e-4);
  EXPECT_GT(plain_residual, 2e-3);  // measured 3.9e-3
}

TEST(TrainingBasis, ReducedClipMeetsTheVisualErrorThatModesAndCorrectionsMiss) {
  const scene::Scene full_scene =
      scene::load_scene(testing_support::write_scene("full.toml", frog_2x2x8("rtol = 1e-7\natol = 1e-8\n", "")));
  const model::Model full_model = model::build_model(full_scene, full_scene.simulation.duration);
  const model::Dynamics full_dynamics(full_model);
  const auto full = clip(full_scene, full_model, full_dynamics);
  const double rest_length = 6.0;

  const Reduced plain("");
  const double plain_error = largest_nodal_error(full, clip(plain.scene, plain.model, *plain.dynamics)) / rest_length;
  const Reduced trained("training_duration = 0.2\n");
  const double trained_error =
      largest_nodal_error(full, clip(trained.scene, trained.model, *trained.dynamics)) / rest_length;
  std::printf("[ training ] 2x2x8 frog over 0.2 s: modes = 30 (r = %d) %.3g, trained (r = %d) %.3g of the length\n",
              plain.dynamics->reduced()->basis().size(), plain_error, trained.dynamics->reduced()->basis().size(),
              trained_error);
  EXPECT_GT(plain_error, 5e-3);  // measured 9.4e-3
  EXPECT_LT(trained_error, 1.5e-3);  // measured 6.6e-4
}
