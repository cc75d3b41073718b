// Reduced dynamics numerics (solve/projected_system.hpp, reduced_basis.hpp,
// linearised_stiffness.hpp, m_orthonormal.hpp) on a held elastic column
// (C3D20 box, ZMIN fixed) with Rayleigh damping and gravity:
//   M u'' = f_g - K u - (alpha M + beta K) u'.
// Checked against independent references: the full model integrated by the
// sparse path (a full basis, r = n, must reproduce it to the integrator's
// tolerance), the analytic damped oscillator (a single mode), the static
// solution by Cholesky (a static correction), and the same projection with
// and without the linear force split.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fem/box_mesh.hpp"
#include "fem/elastic_body.hpp"
#include "solve/cvode_integrator.hpp"
#include "solve/linear_force_split.hpp"
#include "solve/linearised_stiffness.hpp"
#include "solve/m_orthonormal.hpp"
#include "solve/modal_analysis.hpp"
#include "solve/modal_derivatives.hpp"
#include "solve/projected_system.hpp"
#include "solve/reduced_basis.hpp"
#include "solve/sparse_cholesky.hpp"
#include "solve/newton_equilibrium.hpp"
#include "solve/subspace_equilibrium.hpp"

using namespace myofem;
using solve::SparseMatrix;

namespace {

fem::ElasticBody make_column(int bricks, bool held = true) {
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 6.0}, {1, 1, bricks});
  std::vector<int> fixed;
  if (held)
    for (int node : mesh.node_sets.at("ZMIN"))
      for (int d = 0; d < 3; ++d) fixed.push_back(3 * node + d);
  return fem::ElasticBody(mesh, {1000.0, 0.45, 1.04}, fixed);
}

// f = load - K u - C v, C = alpha M + beta K; its own linear split (no remainder)
class LinearColumn : public solve::SecondOrderSystem, public solve::LinearForceSplit {
 public:
  LinearColumn(const fem::ElasticBody& body, double alpha, double beta, const Eigen::Vector3d& gravity)
      : m_mass(body.consistent_mass()), m_stiffness(body.stiffness()) {
    m_damping = alpha * m_mass + beta * m_stiffness;
    m_damping.makeCompressed();
    m_load = body.body_force(gravity);
  }
  int size() const override { return static_cast<int>(m_mass.rows()); }
  const SparseMatrix& mass() const override { return m_mass; }
  void force(double time, const Eigen::VectorXd& u, const Eigen::VectorXd& v, Eigen::VectorXd& f) const override {
    f = m_load;
    f.noalias() -= m_stiffness * u;
    f.noalias() -= m_damping * v;
    Eigen::VectorXd g(size());
    remainder_force(time, u, v, g);
    f += g;
  }
  void tangents(double, const Eigen::VectorXd&, const Eigen::VectorXd&, SparseMatrix& k,
                SparseMatrix& d) const override {
    std::copy_n(m_stiffness.valuePtr(), m_stiffness.nonZeros(), k.valuePtr());
    std::copy_n(m_damping.valuePtr(), m_damping.nonZeros(), d.valuePtr());
  }
  bool symmetric_tangents() const override { return true; }

  const SparseMatrix& linear_stiffness() const override { return m_stiffness; }
  const SparseMatrix& linear_damping() const override { return m_damping; }
  const Eigen::VectorXd& constant_force() const override { return m_load; }
  void remainder_force(double, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::VectorXd& g) const override {
    g.setZero();
  }
  void remainder_tangents(double, const Eigen::VectorXd&, const Eigen::VectorXd&, SparseMatrix& k,
                          SparseMatrix& d) const override {
    k.setZero();
    d.setZero();
  }

  const SparseMatrix& stiffness() const { return m_stiffness; }
  const Eigen::VectorXd& load() const { return m_load; }

 private:
  SparseMatrix m_mass, m_stiffness, m_damping;
  Eigen::VectorXd m_load;
};

// a nonlinear remainder on top: a cubic spring on DOF `dof` toward zero, g = -c u^3
class CubicSpringColumn : public LinearColumn {
 public:
  CubicSpringColumn(const fem::ElasticBody& body, int dof, double c)
      : LinearColumn(body, 1.0, 1e-4, {0.0, -980.0, 0.0}), m_dof(dof), m_c(c) {}
  void remainder_force(double, const Eigen::VectorXd& u, const Eigen::VectorXd&, Eigen::VectorXd& g) const override {
    g.setZero();
    g[m_dof] = -m_c * u[m_dof] * u[m_dof] * u[m_dof];
  }
  void remainder_tangents(double, const Eigen::VectorXd& u, const Eigen::VectorXd&, SparseMatrix& k,
                          SparseMatrix& d) const override {
    k.setZero();
    d.setZero();
    k.coeffRef(m_dof, m_dof) = 3.0 * m_c * u[m_dof] * u[m_dof];
    k.makeCompressed();
  }
  void tangents(double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v, SparseMatrix& k,
                SparseMatrix& d) const override {
    LinearColumn::tangents(t, u, v, k, d);
    k.coeffRef(m_dof, m_dof) += 3.0 * m_c * u[m_dof] * u[m_dof];
  }

 private:
  int m_dof;
  double m_c;
};

solve::IntegratorOptions tight(solve::IntegratorOptions::LinearSolver solver) {
  solve::IntegratorOptions options;
  options.rtol = 1e-10;
  options.atol = 1e-12;
  options.linear_solver = solver;
  return options;
}

/// The 8 lowest modes of the tangent at rest and the static response to the load.
solve::ReducedBasis modes_and_correction(const LinearColumn& system) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
  const solve::LinearisedStiffness stiffness(system, 0.0, zero, zero);
  solve::BasisParts parts;
  parts.modes = stiffness.lowest_modes(8);
  parts.corrections = stiffness.static_response(system.load());
  return solve::make_reduced_basis(system.mass(), parts);
}

/// The reduced model's sag from rest to `end` (s) with one linear solver and
/// Newton matrix, at rtol 1e-8, expanded to full displacements.
Eigen::VectorXd reduced_sag(const solve::ProjectedSystem& reduced, const solve::ReducedBasis& basis,
                            solve::IntegratorOptions::LinearSolver solver,
                            solve::IntegratorOptions::NewtonMatrix matrix, double end) {
  solve::IntegratorOptions options = tight(solver);
  options.rtol = 1e-8;
  options.atol = 1e-10;
  options.newton_matrix = matrix;
  options.atol_scale = basis.vectors().cwiseAbs().colwise().maxCoeff().cwiseInverse().transpose();
  solve::CvodeIntegrator integrator(reduced, options);
  const int r = basis.size();
  integrator.initialize(0.0, Eigen::VectorXd::Zero(r), Eigen::VectorXd::Zero(r));
  Eigen::VectorXd q, p;
  integrator.solution_at(end, q, p);
  EXPECT_GT(integrator.stats().steps, 10);
  return reduced.expand(q);
}

}  // namespace

TEST(MOrthonormalize, GivesAnMOrthonormalBasisOfTheSameSpanAndDropsDependentColumns) {
  const fem::ElasticBody body = make_column(2);
  const SparseMatrix mass = body.consistent_mass();
  const Eigen::Index n = mass.rows();
  Eigen::MatrixXd columns = Eigen::MatrixXd::Random(n, 5);
  columns.col(3) = 2.0 * columns.col(0) - 0.5 * columns.col(2);  // dependent
  columns.col(4).setZero();
  solve::MOrthonormalSet result;
  ASSERT_EQ(solve::m_orthonormal_append(mass, columns, 1e-8, result), (std::vector<int>{0, 1, 2}));
  EXPECT_LT((result.mass_vectors - mass * result.vectors).norm(), 1e-12 * result.mass_vectors.norm());
  const Eigen::MatrixXd gram = result.vectors.transpose() * mass * result.vectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(3, 3)).cwiseAbs().maxCoeff(), 1e-12);
  // every input column lies in the span: its M-projection onto it is itself
  for (int j = 0; j < 4; ++j) {
    const Eigen::VectorXd c = columns.col(j);
    const Eigen::VectorXd projected = result.vectors * (result.vectors.transpose() * (mass * c));
    EXPECT_LT((projected - c).norm(), 1e-10 * c.norm()) << j;
  }
}

TEST(LinearisedStiffness, ModesAndStaticResponseMatchTheDirectSolvers) {
  // 4 bricks: the dense eigensolver; 12 (432 DOFs): Lanczos on the factorisation
  for (const int bricks : {4, 12}) {
    SCOPED_TRACE(bricks);
    const fem::ElasticBody body = make_column(bricks);
    const LinearColumn column(body, 0.0, 0.0, {0.0, -980.0, 0.0});
    const int n = column.size();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const solve::LinearisedStiffness stiffness(column, 0.0, zero, zero);
    EXPECT_EQ(stiffness.shift(), 0.0);
    const solve::Modes reference = solve::lowest_modes(column.stiffness(), column.mass(), 12);
    const solve::Modes modes = stiffness.lowest_modes(12);
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(modes.eigenvalues[i], reference.eigenvalues[i], 1e-9 * reference.eigenvalues[i]);
    solve::SparseCholesky cholesky;
    cholesky.factorize(column.stiffness());
    const Eigen::VectorXd expected = cholesky.solve(column.load());
    EXPECT_LT((stiffness.static_response(column.load()) - expected).norm(), 1e-12 * expected.norm());

    const double cutoff = std::sqrt(reference.eigenvalues[7]) * 1.0001;
    const solve::Modes below = stiffness.modes_below(cutoff, 100);
    EXPECT_EQ(below.eigenvalues.size(), 8);
  }
}

TEST(LinearisedStiffness, ModesOfASupernodalFactorMatchTheGeneralisedShiftInvertSolver) {
  // 4 x 4 x 8 bricks: CHOLMOD's supernodal LL^T, so the modes
  // come from Lanczos on L^-1 P M P^T L^-T; the reference is modal_analysis's
  // generalised shift-invert Lanczos on a factorisation of its own
  // (held, and free: K_s - sigma M factorised, six rigid modes)
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 3.0}, {4, 4, 8});
  for (const bool held : {true, false}) {
    SCOPED_TRACE(held);
    std::vector<int> fixed;
    if (held)
      for (int node : mesh.node_sets.at("ZMIN"))
        for (int d = 0; d < 3; ++d) fixed.push_back(3 * node + d);
    const fem::ElasticBody body(mesh, {1000.0, 0.45, 1.04}, fixed);
    const LinearColumn column(body, 0.0, 0.0, {0.0, -980.0, 0.0});
    solve::SparseCholesky cholesky;
    cholesky.factorize(column.stiffness() + column.mass());
    ASSERT_TRUE(cholesky.is_ll());
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(column.size());
    const solve::LinearisedStiffness stiffness(column, 0.0, zero, zero);
    EXPECT_EQ(stiffness.shift() < 0.0, !held);
    const solve::Modes reference = solve::lowest_modes(column.stiffness(), column.mass(), 16);
    const solve::Modes modes = stiffness.lowest_modes(16);
    const Eigen::MatrixXd gram = modes.shapes.transpose() * column.mass() * modes.shapes;
    EXPECT_LT((gram - Eigen::MatrixXd::Identity(16, 16)).cwiseAbs().maxCoeff(), 1e-10);
    const int rigid = held ? 0 : 6;
    for (int i = 0; i < rigid; ++i) EXPECT_LT(std::abs(modes.eigenvalues[i]), 1e-6 * modes.eigenvalues[rigid]) << i;
    for (int i = rigid; i < 16; ++i) {
      EXPECT_NEAR(modes.eigenvalues[i], reference.eigenvalues[i], 1e-9 * reference.eigenvalues[i]) << i;
      // K phi = omega^2 M phi, to the Lanczos tolerance
      const Eigen::VectorXd residual =
          column.stiffness() * modes.shapes.col(i) - modes.eigenvalues[i] * (column.mass() * modes.shapes.col(i));
      EXPECT_LT(residual.norm(), 1e-7 * modes.eigenvalues[i] * (column.mass() * modes.shapes.col(i)).norm()) << i;
    }
  }
}

TEST(LinearisedStiffness, AFreeBodyIsShiftedAndKeepsItsSixRigidModes) {
  const fem::ElasticBody body = make_column(4, false);
  const LinearColumn column(body, 0.0, 0.0, {0.0, 0.0, 0.0});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(column.size());
  const solve::LinearisedStiffness stiffness(column, 0.0, zero, zero);
  EXPECT_LT(stiffness.shift(), 0.0);
  const solve::Modes modes = stiffness.lowest_modes(8);
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(modes.eigenvalues[i]), 1e-6 * modes.eigenvalues[6]) << i;
  EXPECT_GT(modes.eigenvalues[6], 0.0);
}

// the first test: r = n reproduces the full linear model to the integrator's tolerance
TEST(ProjectedSystem, FullBasisReproducesTheFullModel) {
  const fem::ElasticBody body = make_column(2);
  const LinearColumn column(body, 2.0, 3e-4, {0.0, -980.0, 0.0});
  const int n = column.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const solve::LinearisedStiffness stiffness(column, 0.0, zero, zero);
  solve::BasisParts parts;
  parts.modes = stiffness.lowest_modes(n);
  const solve::ReducedBasis basis = solve::make_reduced_basis(column.mass(), parts);
  ASSERT_EQ(basis.size(), n);
  const solve::ProjectedSystem reduced(column, basis.vectors(), &column);

  solve::CvodeIntegrator full_integrator(column, tight(solve::IntegratorOptions::LinearSolver::reduced));
  solve::CvodeIntegrator reduced_integrator(reduced, tight(solve::IntegratorOptions::LinearSolver::dense_tangents));
  full_integrator.initialize(0.0, zero, zero);
  reduced_integrator.initialize(0.0, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
  double error = 0.0, scale = 0.0;
  Eigen::VectorXd u, v, q, p;
  for (int k = 1; k <= 40; ++k) {
    const double t = 0.01 * k;
    full_integrator.solution_at(t, u, v);
    reduced_integrator.solution_at(t, q, p);
    error = std::max(error, (reduced.expand(q) - u).lpNorm<Eigen::Infinity>());
    scale = std::max(scale, u.lpNorm<Eigen::Infinity>());
  }
  EXPECT_GT(scale, 0.1);  // cm: it really sags
  EXPECT_LT(error, 1e-7 * scale);
}

// the second test: one mode alone is the damped oscillator
// q'' + (alpha + beta w^2) q' + w^2 q = 0, zeta = alpha / 2w + beta w / 2
TEST(ProjectedSystem, SingleModeFreeVibrationMatchesItsAnalyticFrequencyAndDecay) {
  const fem::ElasticBody body = make_column(4);
  const double alpha = 0.1, beta = 2e-3;
  const LinearColumn column(body, alpha, beta, {0.0, 0.0, 0.0});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(column.size());
  const solve::LinearisedStiffness stiffness(column, 0.0, zero, zero);
  const solve::Modes modes = stiffness.lowest_modes(10);
  for (int mode : {0, 9}) {
    solve::BasisParts parts;
    parts.modes = solve::Modes{modes.eigenvalues.segment(mode, 1), modes.shapes.col(mode)};
    const solve::ReducedBasis basis = solve::make_reduced_basis(column.mass(), parts);
    const solve::ProjectedSystem reduced(column, basis.vectors());  // full evaluation, no split
    const double omega = std::sqrt(modes.eigenvalues[mode]);
    const double zeta = alpha / (2.0 * omega) + beta * omega / 2.0;
    ASSERT_LT(zeta, 0.5);
    const double omega_d = omega * std::sqrt(1.0 - zeta * zeta);
    const double amplitude = 0.05 / basis.vectors().cwiseAbs().maxCoeff();  // 0.05 cm at the tip
    solve::CvodeIntegrator integrator(reduced, tight(solve::IntegratorOptions::LinearSolver::dense_tangents));
    integrator.initialize(0.0, Eigen::VectorXd::Constant(1, amplitude), Eigen::VectorXd::Zero(1));
    Eigen::VectorXd q, p;
    double error = 0.0;
    const double period = 2.0 * M_PI / omega_d;
    for (int k = 1; k <= 200; ++k) {
      const double t = 3.0 * period * k / 200;
      integrator.solution_at(t, q, p);
      const double expected = amplitude * std::exp(-zeta * omega * t) *
                              (std::cos(omega_d * t) + zeta * omega / omega_d * std::sin(omega_d * t));
      error = std::max(error, std::abs(q[0] - expected));
    }
    EXPECT_LT(error, 1e-7 * amplitude) << "mode " << mode + 1 << ", " << omega / (2 * M_PI) << " Hz, zeta " << zeta;
  }
}

TEST(ProjectedSystem, SplitAndFullEvaluationAgree) {
  const fem::ElasticBody body = make_column(3);
  const int tip_dof = body.dofs().free_index(3 * body.mesh().node_sets.at("ZMAX").front() + 1);
  const CubicSpringColumn column(body, tip_dof, 5e4);
  const int n = column.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const solve::LinearisedStiffness stiffness(column, 0.0, zero, zero);
  solve::BasisParts parts;
  parts.modes = stiffness.lowest_modes(6);
  parts.corrections = stiffness.static_response(column.load());
  const solve::ReducedBasis basis = solve::make_reduced_basis(column.mass(), parts);
  ASSERT_EQ(basis.size(), 7);
  const solve::ProjectedSystem split(column, basis.vectors(), &column), whole(column, basis.vectors());
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(7, -0.3, 0.4), p = Eigen::VectorXd::LinSpaced(7, 2.0, -1.0);
  Eigen::VectorXd f_split(7), f_whole(7);
  split.force(0.0, q, p, f_split);
  whole.force(0.0, q, p, f_whole);
  EXPECT_LT((f_split - f_whole).norm(), 1e-10 * f_whole.norm());
  Eigen::MatrixXd k_split, d_split, k_whole, d_whole;
  split.dense_tangents(0.0, q, p, k_split, d_split);
  whole.dense_tangents(0.0, q, p, k_whole, d_whole);
  EXPECT_LT((k_split - k_whole).norm(), 1e-10 * k_whole.norm());
  EXPECT_LT((d_split - d_whole).norm(), 1e-10 * d_whole.norm());
  // again elsewhere: the split's remainder touches one row, kept from the first call
  split.dense_tangents(0.0, 2.0 * q, p, k_split, d_split);
  whole.dense_tangents(0.0, 2.0 * q, p, k_whole, d_whole);
  EXPECT_LT((k_split - k_whole).norm(), 1e-10 * k_whole.norm());
  split.dense_tangents(0.0, q, p, k_split, d_split);
  // and the tangent is the force's derivative (central differences)
  const double h = 1e-6;
  for (int j = 0; j < 7; ++j) {
    Eigen::VectorXd ahead = q, behind = q, fa(7), fb(7);
    ahead[j] += h;
    behind[j] -= h;
    split.force(0.0, ahead, p, fa);
    split.force(0.0, behind, p, fb);
    EXPECT_LT(((fb - fa) / (2 * h) - k_split.col(j)).norm(), 1e-6 * k_split.norm()) << j;
  }
}

// a remainder coupling one DOF to another only one way, g_a = -c u_b: its
// tangent's one entry is off the diagonal and not mirrored, so a projection
// that read it transposed would show
class OneWayCouplingColumn : public LinearColumn {
 public:
  OneWayCouplingColumn(const fem::ElasticBody& body, int a, int b, double c)
      : LinearColumn(body, 1.0, 1e-4, {0.0, -980.0, 0.0}), m_a(a), m_b(b), m_c(c) {}
  void remainder_force(double, const Eigen::VectorXd& u, const Eigen::VectorXd&, Eigen::VectorXd& g) const override {
    g.setZero();
    g[m_a] = -m_c * u[m_b];
  }
  void remainder_tangents(double, const Eigen::VectorXd&, const Eigen::VectorXd&, SparseMatrix& k,
                          SparseMatrix& d) const override {
    k.setZero();
    d.setZero();
    k.coeffRef(m_a, m_b) = m_c;  // left uncompressed, as a caller's buffer may be
  }
  bool symmetric_tangents() const override { return false; }

 private:
  int m_a, m_b;
  double m_c;
};

TEST(ProjectedSystem, TangentProjectionIsPhiTransposeKPhiForAnUnsymmetricTangent) {
  const fem::ElasticBody body = make_column(3);
  const int n = body.dofs().num_free();
  const int a = n - 2, b = 5;
  const OneWayCouplingColumn column(body, a, b, 3e3);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const solve::LinearisedStiffness stiffness(column, 0.0, zero, zero);
  solve::BasisParts parts;
  parts.modes = stiffness.lowest_modes(5);
  const solve::ReducedBasis basis = solve::make_reduced_basis(column.mass(), parts);
  const Eigen::MatrixXd& phi = basis.vectors();
  const solve::ProjectedSystem split(column, phi, &column);
  Eigen::MatrixXd k, d;
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(5, -0.2, 0.3);
  split.dense_tangents(0.0, q, q, k, d);
  Eigen::MatrixXd full = Eigen::MatrixXd(column.stiffness());
  full(a, b) += 3e3;
  const Eigen::MatrixXd expected = phi.transpose() * full * phi;
  EXPECT_LT((k - expected).norm(), 1e-12 * expected.norm());
  // M Phi handed in checks the same M-orthonormality
  EXPECT_NO_THROW(solve::ProjectedSystem(column, phi, &column, nullptr, &basis.set.mass_vectors));
  const Eigen::MatrixXd twice = 2.0 * phi, mass_twice = 2.0 * basis.set.mass_vectors;
  EXPECT_THROW(solve::ProjectedSystem(column, twice, &column, nullptr, &mass_twice), std::invalid_argument);
  // the coupling's own part is not symmetric: a transposed read would miss it by this much
  const Eigen::MatrixXd coupling = 3e3 * phi.row(a).transpose() * phi.row(b);
  EXPECT_GT((coupling - coupling.transpose()).norm(), 1e-3 * coupling.norm());
}

TEST(ProjectedSystem, DenseReducedNewtonSolverOfAnUnsymmetricTangentMatchesCvodesDenseSolver) {
  // the one-way coupling's reduced tangent is not symmetric: the dense Newton
  // system of its symmetric part (the default, an approximate Jacobian) and of
  // the exact matrix (LU) converge to what CVODE's dense LU on the 2r state does
  const fem::ElasticBody body = make_column(3);
  const int n = body.dofs().num_free();
  const OneWayCouplingColumn column(body, n - 2, 5, 3e3);
  const solve::ReducedBasis basis = modes_and_correction(column);
  const solve::ProjectedSystem reduced(column, basis.vectors(), &column);
  ASSERT_FALSE(reduced.symmetric_tangents());
  using Solver = solve::IntegratorOptions::LinearSolver;
  using Matrix = solve::IntegratorOptions::NewtonMatrix;
  std::vector<Eigen::VectorXd> results;
  for (const auto& [solver, matrix] : {std::pair{Solver::dense_tangents, Matrix::exact},
                                       std::pair{Solver::dense_reduced, Matrix::symmetric},
                                       std::pair{Solver::dense_reduced, Matrix::exact}})
    results.push_back(reduced_sag(reduced, basis, solver, matrix, 0.3));
  const double scale = results[0].lpNorm<Eigen::Infinity>();
  ASSERT_GT(scale, 1e-3);  // it sagged
  EXPECT_LT((results[0] - results[1]).lpNorm<Eigen::Infinity>(), 1e-6 * scale);
  EXPECT_LT((results[0] - results[2]).lpNorm<Eigen::Infinity>(), 1e-6 * scale);
}

// a static correction: with K^-1 f_g in the basis, the reduced equilibrium is the full one
TEST(ProjectedSystem, StaticCorrectionGivesTheStaticSolutionExactly) {
  const fem::ElasticBody body = make_column(4);
  const LinearColumn column(body, 0.0, 0.0, {0.0, -980.0, 0.0});
  const int n = column.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const solve::LinearisedStiffness stiffness(column, 0.0, zero, zero);
  const Eigen::VectorXd exact = stiffness.static_response(column.load());
  for (bool corrected : {false, true}) {
    solve::BasisParts parts;
    parts.modes = stiffness.lowest_modes(3);
    if (corrected) parts.corrections = exact;
    const solve::ReducedBasis basis = solve::make_reduced_basis(column.mass(), parts);
    const solve::ProjectedSystem reduced(column, basis.vectors(), &column);
    // linear: K_r q = f_r
    Eigen::MatrixXd k, d;
    reduced.dense_tangents(0.0, Eigen::VectorXd::Zero(basis.size()), Eigen::VectorXd::Zero(basis.size()), k, d);
    Eigen::VectorXd f(basis.size());
    reduced.force(0.0, Eigen::VectorXd::Zero(basis.size()), Eigen::VectorXd::Zero(basis.size()), f);
    const Eigen::VectorXd u = reduced.expand(k.ldlt().solve(f));
    const double error = (u - exact).lpNorm<Eigen::Infinity>() / exact.lpNorm<Eigen::Infinity>();
    if (corrected)
      EXPECT_LT(error, 1e-10);
    else
      EXPECT_GT(error, 1e-4);  // three modes alone miss the static shape
  }
}

TEST(ProjectedSystem, DenseReducedNewtonSolverMatchesCvodesDenseSolver) {
  // CVODE's own dense LU on the 2r state (exact Jacobian) and our r x r dense
  // Newton system take the same steps on the same reduced equations
  const fem::ElasticBody body = make_column(3);
  const int tip_dof = body.dofs().free_index(3 * body.mesh().node_sets.at("ZMAX").front() + 1);
  const CubicSpringColumn column(body, tip_dof, 5e4);
  const solve::ReducedBasis basis = modes_and_correction(column);
  const solve::ProjectedSystem reduced(column, basis.vectors(), &column);
  using Solver = solve::IntegratorOptions::LinearSolver;
  const auto default_matrix = solve::IntegratorOptions{}.newton_matrix;
  std::vector<Eigen::VectorXd> results;
  for (Solver solver : {Solver::dense_tangents, Solver::dense_reduced})
    results.push_back(reduced_sag(reduced, basis, solver, default_matrix, 0.5));
  EXPECT_LT((results[0] - results[1]).lpNorm<Eigen::Infinity>(), 1e-6 * results[0].lpNorm<Eigen::Infinity>());
}

TEST(ExcitedModes, ModesNoLoadMovesAreSkipped) {
  // a column loaded symmetrically (gravity along its axis) leaves its bending modes at rest
  const fem::ElasticBody body = make_column(4);
  const LinearColumn column(body, 0.0, 0.0, {0.0, 0.0, -980.0});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(column.size());
  const solve::LinearisedStiffness stiffness(column, 0.0, zero, zero);
  const solve::Modes pool = stiffness.lowest_modes(20);
  int skipped = 0;
  const solve::Modes excited = solve::excited_modes(pool, column.load(), 3, 1e-8, &skipped);
  ASSERT_EQ(excited.eigenvalues.size(), 3);
  EXPECT_GT(skipped, 0);
  const Eigen::VectorXd participation = (pool.shapes.transpose() * column.load()).cwiseAbs();
  const double largest = participation.maxCoeff();
  int kept = 0;
  for (int i = 0; i < 20 && kept < 3; ++i) {
    if (pool.eigenvalues[i] == excited.eigenvalues[kept]) {
      EXPECT_GT(participation[i], 1e-3 * largest) << i;  // the axial modes
      ++kept;
    } else {
      EXPECT_LT(participation[i], 1e-10 * largest) << i;  // bending and torsion: untouched by symmetry
    }
  }
  EXPECT_EQ(kept, 3);
  EXPECT_EQ(skipped + 3, static_cast<int>(std::find(pool.eigenvalues.data(), pool.eigenvalues.data() + 20,
                                                    excited.eigenvalues[2]) - pool.eigenvalues.data()) + 1);
}

TEST(ModalDerivatives, VanishForALinearModelAndMatchACubicSpringsAnalyticDerivatives) {
  const fem::ElasticBody body = make_column(3);
  const LinearColumn linear(body, 0.0, 0.0, {0.0, 0.0, 0.0});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(linear.size());
  const solve::LinearisedStiffness linear_stiffness(linear, 0.0, zero, zero);
  const solve::Modes linear_modes = linear_stiffness.lowest_modes(3);
  const Eigen::MatrixXd none =
      solve::modal_derivatives(linear, linear_stiffness, 0.0, zero, zero, linear_modes.shapes, 3, 1e-3);
  EXPECT_EQ(none.cols(), 6);
  EXPECT_LT(none.cwiseAbs().maxCoeff(), 1e-9);

  // a cubic spring g = -c u_t^3 on DOF t: dK/dq_j phi_i = 6 c u_t phi_j[t] phi_i[t] e_t
  const int tip_dof = body.dofs().free_index(3 * body.mesh().node_sets.at("ZMAX").front() + 1);
  const CubicSpringColumn cubic(body, tip_dof, 5e4);
  const Eigen::VectorXd sagged = Eigen::VectorXd::Unit(cubic.size(), tip_dof) * 0.3;
  const solve::LinearisedStiffness stiffness(cubic, 0.0, sagged, zero);
  const solve::Modes modes = stiffness.lowest_modes(2);
  const Eigen::MatrixXd psi = solve::modal_derivatives(cubic, stiffness, 0.0, sagged, zero, modes.shapes, 2, 1e-4);
  // through the split: only the cubic remainder's tangent differenced, the same derivatives
  const Eigen::MatrixXd psi_split =
      solve::modal_derivatives(cubic, stiffness, 0.0, sagged, zero, modes.shapes, 2, 1e-4, &cubic);
  EXPECT_LT((psi_split - psi).cwiseAbs().maxCoeff(), 1e-6 * psi.cwiseAbs().maxCoeff());
  const double c = 5e4, u = 0.3;
  const Eigen::VectorXd unit_response = stiffness.static_response(Eigen::VectorXd::Unit(cubic.size(), tip_dof));
  const double scale = 6.0 * c * u * modes.shapes.row(tip_dof).squaredNorm() * unit_response.norm();
  ASSERT_GT(scale, 0.0);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i <= j; ++i) {
      const Eigen::VectorXd expected = -6.0 * c * u * modes.shapes(tip_dof, j) * modes.shapes(tip_dof, i) * unit_response;
      EXPECT_LT((psi.col(j * (j + 1) / 2 + i) - expected).norm(), 1e-5 * scale) << i << "," << j;
    }
}

// Newton steps that grow a basis reach the full model's own equilibrium (Newton on all DOFs)
TEST(SubspaceEquilibrium, ReachesTheFullEquilibriumAndKeepsItInTheSpan) {
  const fem::ElasticBody body = make_column(3);
  const int tip_dof = body.dofs().free_index(3 * body.mesh().node_sets.at("ZMAX").front() + 1);
  const CubicSpringColumn column(body, tip_dof, 2e5);
  const int n = column.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd expected = solve::solve_equilibrium(column, 0.0, zero).displacement;
  const solve::LinearisedStiffness at_rest(column, 0.0, zero, zero);
  solve::BasisParts parts;
  parts.corrections = at_rest.static_response(column.load());
  solve::ReducedBasis basis = solve::make_reduced_basis(column.mass(), parts);
  ASSERT_EQ(basis.size(), 1);
  const solve::SubspaceEquilibrium found = solve::subspace_equilibrium(column, &column, 0.0, basis, zero, &at_rest);
  EXPECT_TRUE(found.converged);
  EXPECT_GE(found.iterations, 1);                    // the cubic spring bends the response: more than K^-1 f
  EXPECT_EQ(basis.size(), 1 + found.iterations);     // each step joined the basis
  EXPECT_LT((found.displacement - expected).lpNorm<Eigen::Infinity>(), 1e-9 * expected.lpNorm<Eigen::Infinity>());
  const Eigen::VectorXd in_span = basis.vectors() * basis.coordinates_of(expected);
  EXPECT_LT((in_span - expected).lpNorm<Eigen::Infinity>(), 1e-9 * expected.lpNorm<Eigen::Infinity>());
}

// The last tangent comes back (the eigen-solve's, with no factorisation of its
// own) and is the tangent at the equilibrium to the tolerance; a tolerance
// below the Galerkin solves' accuracy ends where the steps stall, converged
TEST(SubspaceEquilibrium, ReturnsTheTangentThereAndEndsWhereTheStepsStall) {
  const fem::ElasticBody body = make_column(3);
  const int tip_dof = body.dofs().free_index(3 * body.mesh().node_sets.at("ZMAX").front() + 1);
  const CubicSpringColumn column(body, tip_dof, 2e5);
  const int n = column.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd expected = solve::solve_equilibrium(column, 0.0, zero).displacement;
  const solve::LinearisedStiffness at_rest(column, 0.0, zero, zero);
  for (const double tolerance : {1e-10, 1e-18}) {
    SCOPED_TRACE(tolerance);
    solve::BasisParts parts;
    parts.corrections = at_rest.static_response(column.load());
    solve::ReducedBasis basis = solve::make_reduced_basis(column.mass(), parts);
    solve::SubspaceEquilibriumOptions options;
    options.tolerance = tolerance;
    const solve::SubspaceEquilibrium found =
        solve::subspace_equilibrium(column, &column, 0.0, basis, zero, &at_rest, options);
    EXPECT_TRUE(found.converged);
    EXPECT_LT(found.iterations, 10);
    EXPECT_LT((found.displacement - expected).lpNorm<Eigen::Infinity>(), 1e-9 * expected.lpNorm<Eigen::Infinity>());
    ASSERT_TRUE(found.tangent);
    EXPECT_LT(found.tangent_offset, 1e-8);
    const solve::LinearisedStiffness there(column, 0.0, found.displacement, zero);
    EXPECT_LT((found.tangent->stiffness() - there.stiffness()).norm(), 1e-7 * there.stiffness().norm());
    const Eigen::VectorXd response = there.static_response(column.load());
    EXPECT_LT((found.tangent->static_response(column.load()) - response).norm(), 1e-7 * response.norm());
  }
}
