// The muscle's force contributors: the analytic tangents of fiber and tendon
// forces (stiffness -df/du and damping -df/dv, including the force-velocity
// coupling) match central finite differences at perturbed, moving states.

#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <utility>

#include "fem/box_mesh.hpp"
#include "model/model.hpp"
#include "model/muscle_system.hpp"

using namespace myofem;

namespace {

struct Fixture {
  std::unique_ptr<fem::ElasticBody> body;
  std::unique_ptr<model::ElasticOperators> operators;
  std::unique_ptr<model::MuscleSystem> system;
};

Fixture frog(bool force_velocity, double activation, double stiffness_damping,
             std::optional<fem::NonlinearModel> material = std::nullopt) {
  Fixture f;
  fem::Mesh mesh = fem::generate_box({1.0, 1.0, 6.0}, {1, 1, 4}, {-0.5, -0.5, 0.0});
  f.body = std::make_unique<fem::ElasticBody>(mesh, fem::MaterialConstants{1000.0, 0.49, 1.04}, std::vector<int>{});
  f.operators = std::make_unique<model::ElasticOperators>(
      model::make_elastic_operators(*f.body, {0.0, -980.0, 0.0}, Eigen::VectorXd::Zero(mesh.num_dofs()), 0.5,
                                    stiffness_damping, false, material));
  std::vector<int> all(mesh.num_elements());
  for (int e = 0; e < mesh.num_elements(); ++e) all[e] = e;
  muscle::FiberProperties props;
  props.force_velocity = force_velocity;
  muscle::FiberBundle fibers(muscle::make_edge_fibers(mesh, all, 2, 2.77e5, muscle::ForceSplit::cross_section, 0.0), props);
  std::vector<muscle::TendonGroup> groups;
  for (auto [set, dz] : {std::pair{"ZMIN_CORNERS", -1.0}, std::pair{"ZMAX_CORNERS", 1.0}}) {
    muscle::TendonGroup g;
    g.name = set;
    for (int n : mesh.node_sets.at(set)) {
      g.nodes.push_back(n);
      g.anchors.push_back(mesh.nodes.row(n).transpose() + Eigen::Vector3d(0.0, 0.0, 0.45 * dz));  // pre-stretched
      g.rest_lengths.push_back(0.44);
      g.max_forces.push_back(2.77e5 / 4);
    }
    groups.push_back(g);
  }
  f.system = std::make_unique<model::MuscleSystem>(*f.body, *f.operators, fibers, muscle::TendonSet(groups),
                                                   muscle::Activation(muscle::PiecewiseLinear::constant(activation)));
  return f;
}

}  // namespace

class MuscleTangents : public ::testing::TestWithParam<std::tuple<bool, double, double, double>> {};

TEST_P(MuscleTangents, MatchFiniteDifferences) {
  const auto [force_velocity, activation, stretch, beta] = GetParam();
  const Fixture f = frog(force_velocity, activation, beta);
  const int n = f.system->size();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  // a stretched (or shortened) and jittered state, moving
  Eigen::VectorXd u(n), v(n);
  const auto& nodes = f.body->mesh().nodes;
  for (int node = 0; node < nodes.rows(); ++node)
    for (int d = 0; d < 3; ++d) {
      u[3 * node + d] = (d == 2 ? (stretch - 1.0) * nodes(node, 2) : 0.0) + jitter(rng);
      v[3 * node + d] = 20.0 * jitter(rng);
    }
  solve::SparseMatrix stiffness = f.system->mass(), damping = f.system->mass();
  f.system->tangents(0.0, u, v, stiffness, damping);
  const Eigen::MatrixXd k = Eigen::MatrixXd(stiffness), c = Eigen::MatrixXd(damping);

  Eigen::VectorXd plus(n), minus(n);
  Eigen::MatrixXd k_fd(n, n), c_fd(n, n);
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd du = Eigen::VectorXd::Zero(n);
    du[j] = h;
    f.system->force(0.0, u + du, v, plus);
    f.system->force(0.0, u - du, v, minus);
    k_fd.col(j) = -(plus - minus) / (2 * h);
    // velocities enter linearly except through f_V: a larger step keeps round-off down
    f.system->force(0.0, u, v + 1e3 * du, plus);
    f.system->force(0.0, u, v - 1e3 * du, minus);
    c_fd.col(j) = -(plus - minus) / (2e3 * h);
  }
  // with stiffness damping the stiffness omits d(beta K(u) v)/du, of order beta |v|
  if (beta == 0.0) {
    EXPECT_LT((k - k_fd).cwiseAbs().maxCoeff(), 1e-6 * k_fd.cwiseAbs().maxCoeff());
  }
  EXPECT_LT((c - c_fd).cwiseAbs().maxCoeff(), 1e-5 * c_fd.cwiseAbs().maxCoeff());
}

INSTANTIATE_TEST_SUITE_P(States, MuscleTangents,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(0.0, 0.6, 1.0),
                                            ::testing::Values(0.8, 1.0, 1.25), ::testing::Values(0.0, 1e-3)));

// the linear force split (LinearForceSplit) recomposes the force and the
// tangents: f = f_0 - K_0 u - C_0 v + g, with g the nodal forces alone
TEST(MuscleSystem, LinearSplitRecomposesTheForceAndTangents) {
  for (auto [beta, material] : {std::pair<double, std::optional<fem::NonlinearModel>>{0.0, std::nullopt},
                                 {3e-4, std::nullopt}, {3e-4, fem::NonlinearModel::neo_hookean}}) {
    const Fixture f = frog(true, 0.7, beta, material);
    const model::MuscleSystem& s = *f.system;
    const int n = s.size();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> pick(-0.05, 0.05);
    Eigen::VectorXd u(n), v(n);
    for (int i = 0; i < n; ++i) {
      u[i] = pick(rng);
      v[i] = 10.0 * pick(rng);
    }
    Eigen::VectorXd whole(n), remainder(n);
    s.force(0.0, u, v, whole);
    s.remainder_force(0.0, u, v, remainder);
    const Eigen::VectorXd recomposed =
        s.constant_force() - s.linear_stiffness() * u - s.linear_damping() * v + remainder;
    EXPECT_LT((recomposed - whole).norm(), 1e-12 * whole.norm()) << beta;

    solve::SparseMatrix k = s.mass(), d = s.mass(), k_rest(n, n), d_rest(n, n);
    s.tangents(0.0, u, v, k, d);
    for (int call = 0; call < 2; ++call) s.remainder_tangents(0.0, u, v, k_rest, d_rest);  // the second reuses the pattern
    if (!material) {
      EXPECT_LT(k_rest.nonZeros(), k.nonZeros() / 2);  // only the nodal forces' entries
    }
    EXPECT_LT(solve::SparseMatrix(s.linear_stiffness() + k_rest - k).norm(), 1e-12 * k.norm()) << beta;
    EXPECT_LT(solve::SparseMatrix(s.linear_damping() + d_rest - d).norm(), 1e-12 * d.norm()) << beta;
  }
}
