// A system whose Newton-matrix pattern grows while CVODE integrates it (new
// contact pairs between bodies): two held columns tied at their tips by a
// spring whose cross entries enter mass()'s pattern only at the first
// tangents() from t = 0.08 s on (before, the Jacobian leaves them out). The
// reduced solvers, Cholesky and sparse LU, must follow the grown pattern
// and give the trajectory of the same system with the full pattern from the
// start; the KLU solver, which keeps the pattern it was made with, must
// refuse a pattern that grew rather than write past its matrix.

#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

#include "fem/box_mesh.hpp"
#include "fem/elastic_body.hpp"
#include "solve/block_diagonal_pattern.hpp"
#include "solve/cvode_integrator.hpp"
#include "util/errors.hpp"

using namespace myofem;
using solve::SparseMatrix;

namespace {

fem::ElasticBody make_column() {
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 6.0}, {1, 1, 3});
  std::vector<int> fixed;
  for (int node : mesh.node_sets.at("ZMIN"))
    for (int d = 0; d < 3; ++d) fixed.push_back(3 * node + d);
  return fem::ElasticBody(mesh, {1000.0, 0.45, 1.04}, fixed);
}

class TiedColumns : public solve::SecondOrderSystem {
 public:
  /// @param[in] grow_time the couplings enter the pattern at the first tangents() from then on (< 0: from the start)
  TiedColumns(const fem::ElasticBody& body, double grow_time, bool symmetric)
      : m_block_mass(body.consistent_mass()), m_block_stiffness(body.stiffness()),
        m_layout({&m_block_mass, &m_block_mass}), m_grow_time(grow_time), m_symmetric(symmetric) {
    const int tip = body.mesh().node_sets.at("ZMAX").front();
    m_tied = {body.dofs().free_index(3 * tip), m_layout.offset(1) + body.dofs().free_index(3 * tip)};
    m_load = Eigen::VectorXd::Zero(size());
    m_load[m_tied.first] = 2.0;
    if (grow_time < 0.0) m_layout.add_couplings({m_tied});
    fill_mass();
  }

  int size() const override { return m_layout.size(); }
  const SparseMatrix& mass() const override { return m_mass; }
  void force(double, const Eigen::VectorXd& u, const Eigen::VectorXd& v, Eigen::VectorXd& f) const override {
    const int n = m_layout.offset(1);
    f = m_load;
    for (int b = 0; b < 2; ++b) {
      f.segment(b * n, n).noalias() -= m_block_stiffness * (u.segment(b * n, n) + 0.01 * v.segment(b * n, n));
      f.segment(b * n, n).noalias() -= 0.5 * (m_block_mass * v.segment(b * n, n));
    }
    const double stretch = u[m_tied.first] - u[m_tied.second];
    f[m_tied.first] -= spring * stretch;
    f[m_tied.second] += spring * stretch;
  }
  void tangents(double time, const Eigen::VectorXd&, const Eigen::VectorXd&, SparseMatrix& stiffness,
                SparseMatrix& damping) const override {
    if (time >= m_grow_time && m_layout.add_couplings({m_tied})) fill_mass();
    if (stiffness.nonZeros() != m_mass.nonZeros()) stiffness = damping = m_mass;
    SparseMatrix block_damping = 0.5 * m_block_mass + 0.01 * m_block_stiffness;
    block_damping.makeCompressed();
    for (int b = 0; b < 2; ++b) {
      m_layout.assign_block(b, m_block_stiffness, 1.0, stiffness);
      m_layout.assign_block(b, block_damping, 1.0, damping);
    }
    stiffness.coeffRef(m_tied.first, m_tied.first) += spring;
    stiffness.coeffRef(m_tied.second, m_tied.second) += spring;
    if (m_layout.holds({m_tied})) {
      stiffness.coeffRef(m_tied.first, m_tied.second) -= spring;
      stiffness.coeffRef(m_tied.second, m_tied.first) -= spring;
    }
  }
  bool symmetric_tangents() const override { return m_symmetric; }
  int revision() const { return m_layout.revision(); }

  static constexpr double spring = 300.0;

 private:
  void fill_mass() const {
    m_mass = m_layout.pattern();
    for (int b = 0; b < 2; ++b) m_layout.assign_block(b, m_block_mass, 1.0, m_mass);
  }

  SparseMatrix m_block_mass, m_block_stiffness;
  mutable solve::BlockDiagonalPattern m_layout;
  mutable SparseMatrix m_mass;
  std::pair<int, int> m_tied;
  Eigen::VectorXd m_load;
  double m_grow_time;
  bool m_symmetric;
};

Eigen::MatrixXd trajectory(const solve::SecondOrderSystem& system, solve::IntegratorOptions::LinearSolver solver) {
  solve::IntegratorOptions options;
  options.linear_solver = solver;
  options.rtol = 1e-7;
  options.atol = 1e-9;
  solve::CvodeIntegrator integrator(system, options);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
  integrator.initialize(0.0, zero, zero);
  Eigen::MatrixXd out(system.size(), 20);
  Eigen::VectorXd u, v;
  for (int k = 0; k < 20; ++k) {
    integrator.solution_at(0.015 * (k + 1), u, v);
    out.col(k) = u;
  }
  return out;
}

}  // namespace

TEST(GrowingPattern, TheReducedSolversFollowAPatternThatGrowsMidIntegration) {
  const fem::ElasticBody body = make_column();
  using Solver = solve::IntegratorOptions::LinearSolver;
  for (const bool symmetric : {true, false})
    for (const Solver solver : {Solver::reduced, Solver::reduced_embedded}) {
      const TiedColumns full(body, -1.0, symmetric), growing(body, 0.08, symmetric);
      EXPECT_EQ(full.revision(), 1);
      EXPECT_EQ(growing.revision(), 0);
      const Eigen::MatrixXd reference = trajectory(full, solver), grown = trajectory(growing, solver);
      EXPECT_EQ(growing.revision(), 1);
      const double scale = reference.cwiseAbs().maxCoeff();
      const double difference = (grown - reference).cwiseAbs().maxCoeff() / scale;
      std::printf("symmetric %d solver %d: relative difference %.2e, the tied column moves %.3g cm\n", symmetric,
                  static_cast<int>(solver), difference, reference.bottomRows(reference.rows() / 2).cwiseAbs().maxCoeff());
      EXPECT_LT(difference, 1e-4);
      EXPECT_GT(reference.bottomRows(reference.rows() / 2).cwiseAbs().maxCoeff(), 1e-3);  // the spring ties them
    }
}

TEST(GrowingPattern, KluRefusesAPatternThatGrew) {
  const fem::ElasticBody body = make_column();
  const TiedColumns growing(body, 0.08, true);
  EXPECT_THROW(trajectory(growing, solve::IntegratorOptions::LinearSolver::klu), std::exception);
}
