// What the subspace equilibrium's full Newton steps reuse, on the frog
// (solve/subspace_equilibrium.cpp): a tangent relinearised into its own
// matrices and factor is a fresh one at that state (the shift of the
// tendon-held body at rest dropped once it hangs), and the Galerkin solves'
// static-only projection has the same stiffness, bit for bit, and no damping.

#include <gtest/gtest.h>

#include <string>

#include "frog_sag_scene.hpp"
#include "model/correction_loads.hpp"
#include "model/model.hpp"
#include "model/static_equilibrium.hpp"
#include "scene/scene.hpp"
#include "solve/linearised_stiffness.hpp"
#include "solve/projected_system.hpp"
#include "solve/reduced_basis.hpp"

using namespace myofem;

namespace {

model::Model frog() {
  const std::string text = testing_support::frog_sag("linear", "duration = 1.0", "");
  const scene::Scene scene = scene::load_scene(testing_support::write_scene("frog.toml", text));
  return model::build_model(scene, scene.simulation.duration);
}

}  // namespace

TEST(SubspaceSteps, ARelinearisedTangentIsAFreshOneAtThatState) {
  const model::Model model = frog();
  const model::MuscleSystem muscle = model.system();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(muscle.size());
  const Eigen::VectorXd hanging = model::static_equilibrium(model, 0.0);
  solve::LinearisedStiffness reused(muscle, 0.0, zero, zero);
  ASSERT_LT(reused.shift(), 0.0);  // at rest the tendons are slack: the body is free, factorised shifted
  reused.relinearise(0.0, hanging, zero);
  const solve::LinearisedStiffness fresh(muscle, 0.0, hanging, zero);
  EXPECT_EQ(fresh.shift(), 0.0);
  EXPECT_EQ(reused.shift(), 0.0);
  EXPECT_EQ((reused.stiffness() - fresh.stiffness()).norm(), 0.0);
  const Eigen::VectorXd load = model::correction_loads(model, hanging).loads.col(0);
  const Eigen::VectorXd response = fresh.static_response(load);
  EXPECT_LT((reused.static_response(load) - response).norm(), 1e-12 * response.norm());
}

TEST(SubspaceSteps, AStaticOnlyProjectionHasTheSameStiffnessAndNoDamping) {
  const model::Model model = frog();
  const model::MuscleSystem muscle = model.system();
  const int n = muscle.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd hanging = model::static_equilibrium(model, 0.0);
  const solve::LinearisedStiffness there(muscle, 0.0, hanging, zero);
  solve::BasisParts parts;
  parts.modes = there.lowest_modes(6);
  parts.corrections = hanging;
  const solve::ReducedBasis basis = solve::make_reduced_basis(muscle.mass(), parts);
  const Eigen::VectorXd q = basis.coordinates_of(hanging), rest = Eigen::VectorXd::Zero(basis.size());
  for (const bool with_split : {true, false}) {
    SCOPED_TRACE(with_split);
    solve::ProjectedSystem dynamic(muscle, basis.vectors(), with_split ? &muscle : nullptr);
    solve::ProjectedSystem statics(muscle, basis.vectors(), with_split ? &muscle : nullptr);
    statics.set_static_only(true);
    solve::SparseMatrix k_dynamic = dynamic.mass(), c_dynamic = dynamic.mass(), k_static = statics.mass(),
                        c_static = statics.mass();
    dynamic.tangents(0.0, q, rest, k_dynamic, c_dynamic);
    statics.tangents(0.0, q, rest, k_static, c_static);
    EXPECT_EQ((k_static - k_dynamic).norm(), 0.0);
    EXPECT_GT(c_dynamic.norm(), 0.0);
    EXPECT_EQ(c_static.norm(), 0.0);
  }
}
