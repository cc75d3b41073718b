// The Newton tangent with a floor stiffness for slack tendons
// (model/slack_tendon_tangent.hpp): it stiffens exactly the tendons below
// the floor, leaves the force and a taut muscle's tangent as they are, and
// the subspace equilibrium it steps reaches the same equilibrium as the
// exact tangent's in fewer full Newton steps on a box whose 9 tendons an end
// go slack and taut from one iterate to the next.

#include <gtest/gtest.h>

#include <string>

#include "frog_sag_scene.hpp"
#include "model/correction_loads.hpp"
#include "model/model.hpp"
#include "model/slack_tendon_tangent.hpp"
#include "model/static_equilibrium.hpp"
#include "muscle/zajac_curves.hpp"
#include "scene/scene.hpp"
#include "solve/linearised_stiffness.hpp"
#include "solve/reduced_basis.hpp"
#include "solve/subspace_equilibrium.hpp"

using namespace myofem;

namespace {

model::Model frog(const std::string& divisions) {
  std::string text = testing_support::frog_sag("linear", "duration = 1.0", "");
  text.replace(text.find("divisions = [1, 1, 4]"), 21, "divisions = " + divisions);
  const scene::Scene scene = scene::load_scene(testing_support::write_scene("frog.toml", text));
  return model::build_model(scene, scene.simulation.duration);
}

}  // namespace

TEST(SlackTendonTangent, StiffensOnlyTheSlackTendonsAndKeepsTheForce) {
  const model::Model model = frog("[1, 1, 4]");
  const model::MuscleSystem muscle = model.system();
  const model::SlackTendonTangent steps(muscle);
  const int n = muscle.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  solve::SparseMatrix k_exact = muscle.mass(), c_exact = muscle.mass(), k = muscle.mass(), c = muscle.mass();

  // at rest every tendon is at its slack length: slope 0, all 8 floored
  ASSERT_EQ(steps.num_floored(0.0, zero), 8);
  muscle.tangents(0.0, zero, zero, k_exact, c_exact);
  steps.tangents(0.0, zero, zero, k, c);
  EXPECT_EQ((c - c_exact).norm(), 0.0);
  const solve::SparseMatrix added = k - k_exact;
  const auto& tendons = muscle.tendons().groups();
  double expected_trace = 0.0;
  for (const auto& group : tendons)
    for (int i = 0; i < group.size(); ++i) {
      const auto at = static_cast<std::size_t>(i);
      const double floor = model::SlackTendonTangent::default_fraction * group.max_forces[at] *
                           muscle::tendon_toe_linear / group.rest_lengths[at];
      // the tendons run along z from their nodes: the floor is the zz entry of each node's block
      const int z = muscle.body().dofs().free_index(3 * group.nodes[at] + 2);
      EXPECT_NEAR(added.coeff(z, z), floor, 1e-9 * floor);
      expected_trace += floor;
    }
  EXPECT_NEAR(added.diagonal().sum(), expected_trace, 1e-9 * expected_trace);
  EXPECT_NEAR(added.cwiseAbs().sum(), expected_trace, 1e-9 * expected_trace);  // nothing else

  Eigen::VectorXd f_exact(n), f(n);
  const Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(n, -0.01, 0.02);
  muscle.force(0.0, u, zero, f_exact);
  steps.force(0.0, u, zero, f);
  EXPECT_EQ((f - f_exact).norm(), 0.0);

  // hanging at its equilibrium the tendons are taut past the floor: the muscle's own tangent, bit for bit
  const Eigen::VectorXd hanging = model::static_equilibrium(model, 0.0);
  ASSERT_EQ(steps.num_floored(0.0, hanging), 0);
  muscle.tangents(0.0, hanging, zero, k_exact, c_exact);
  steps.tangents(0.0, hanging, zero, k, c);
  EXPECT_EQ((k - k_exact).norm(), 0.0);
}

TEST(SlackTendonTangent, SubspaceEquilibriumReachesTheSameEquilibriumInFewerNewtonSteps) {
  const model::Model model = frog("[2, 2, 8]");
  const model::MuscleSystem muscle = model.system();
  const model::SlackTendonTangent floored(muscle);
  const int n = muscle.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const solve::LinearisedStiffness at_rest(muscle, 0.0, zero, zero);
  solve::BasisParts parts;
  const Eigen::MatrixXd loads = model::correction_loads(model, zero).loads;
  parts.corrections.resize(n, loads.cols());
  for (Eigen::Index j = 0; j < loads.cols(); ++j) parts.corrections.col(j) = at_rest.static_response(loads.col(j));
  solve::SubspaceEquilibriumOptions options;
  options.newton.force_scale = model.max_isometric_force;

  solve::ReducedBasis exact_basis = solve::make_reduced_basis(muscle.mass(), parts);
  const solve::SubspaceEquilibrium exact =
      solve::subspace_equilibrium(muscle, &muscle, 0.0, exact_basis, zero, &at_rest, options);
  options.step_tangents = &floored;
  solve::ReducedBasis floored_basis = solve::make_reduced_basis(muscle.mass(), parts);
  const solve::SubspaceEquilibrium found =
      solve::subspace_equilibrium(muscle, &muscle, 0.0, floored_basis, zero, &at_rest, options);

  ASSERT_TRUE(exact.converged);
  ASSERT_TRUE(found.converged);
  const Eigen::VectorXd expected = model::static_equilibrium(model, 0.0);
  const double scale = expected.lpNorm<Eigen::Infinity>();
  EXPECT_LT((exact.displacement - expected).lpNorm<Eigen::Infinity>(), 1e-8 * scale);
  EXPECT_LT((found.displacement - expected).lpNorm<Eigen::Infinity>(), 1e-8 * scale);
  std::printf("full Newton steps: %d with the exact tangent, %d with slack tendons floored\n", exact.iterations,
              found.iterations);
  EXPECT_LT(found.iterations, exact.iterations);
  // at the end no tendon is slack: the tangent returned is the exact one there
  ASSERT_TRUE(found.tangent);
  EXPECT_EQ(floored.num_floored(0.0, found.tangent_state), 0);
}
