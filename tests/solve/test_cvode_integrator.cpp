// Time integration with CVODE (solve/cvode_integrator.hpp) on a held elastic
// column (C3D20 box, ZMIN face fixed) with its own small linear systems
//   M u'' = load - K u - (alpha M + beta K) u'.
// Properties checked: undamped energy is conserved to the tolerance asked;
// the error against a tight-tolerance reference falls as the tolerance
// tightens (BDF + reduced Newton solver, and Adams); the reduced solver and
// CVODE's own dense solver give the same trajectory (and the sparse LU path
// the same as Cholesky); failures in the force become SolverError with the
// simulated time; a damped column under suddenly applied gravity settles on
// the static solution K u = f; a stop time is never stepped over.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "fem/box_mesh.hpp"
#include "fem/elastic_body.hpp"
#include "solve/cvode_integrator.hpp"
#include "solve/modal_analysis.hpp"
#include "solve/second_order_system.hpp"
#include "solve/sparse_cholesky.hpp"
#include "util/errors.hpp"

using namespace myofem;
using solve::CvodeIntegrator;
using solve::IntegratorOptions;
using solve::IntegratorStats;
using solve::SparseMatrix;

namespace {

constexpr double pi = 3.14159265358979323846;

// a 1 x 1 x 6 cm column of `bricks` C3D20 bricks along z, held at ZMIN
fem::ElasticBody make_column(int bricks, double poisson_ratio = 0.49) {
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 6.0}, {1, 1, bricks});
  std::vector<int> fixed;
  for (int node : mesh.node_sets.at("ZMIN"))
    for (int d = 0; d < 3; ++d) fixed.push_back(3 * node + d);
  return fem::ElasticBody(mesh, {1000.0, poisson_ratio, 1.04}, fixed);
}

// M u'' = load - K u - C u', C = alpha M + beta K (all in mass()'s pattern)
class LinearElasticSystem : public solve::SecondOrderSystem {
 public:
  LinearElasticSystem(const fem::ElasticBody& body, double mass_damping, double stiffness_damping)
      : m_mass(body.consistent_mass()), m_stiffness(body.stiffness()),
        m_damping(mass_damping * m_mass + stiffness_damping * m_stiffness),
        m_load(Eigen::VectorXd::Zero(m_mass.rows())) {
    m_damping.makeCompressed();
    // the assembler gives K and M one pattern; C is their sum
    if (m_stiffness.nonZeros() != m_mass.nonZeros() || m_damping.nonZeros() != m_mass.nonZeros())
      throw std::logic_error("test system: K, C and M patterns differ");
  }

  int size() const override { return static_cast<int>(m_mass.rows()); }
  const SparseMatrix& mass() const override { return m_mass; }
  void force(double, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
             Eigen::VectorXd& force) const override {
    force = m_load;
    force.noalias() -= m_stiffness * displacement;
    force.noalias() -= m_damping * velocity;
  }
  void tangents(double, const Eigen::VectorXd&, const Eigen::VectorXd&, SparseMatrix& stiffness,
                SparseMatrix& damping) const override {
    std::copy_n(m_stiffness.valuePtr(), m_stiffness.nonZeros(), stiffness.valuePtr());
    std::copy_n(m_damping.valuePtr(), m_damping.nonZeros(), damping.valuePtr());
  }
  bool symmetric_tangents() const override { return true; }

  void set_load(const Eigen::VectorXd& load) { m_load = load; }
  const SparseMatrix& stiffness() const { return m_stiffness; }

  /// 0.5 v^T M v + 0.5 u^T K u, erg
  double energy(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const {
    return 0.5 * v.dot(m_mass * v) + 0.5 * u.dot(m_stiffness * u);
  }

 private:
  SparseMatrix m_mass, m_stiffness, m_damping;
  Eigen::VectorXd m_load;
};

// the same equations, declared non-symmetric: the reduced solver uses sparse LU
class NonSymmetricFlaggedSystem : public LinearElasticSystem {
 public:
  using LinearElasticSystem::LinearElasticSystem;
  bool symmetric_tangents() const override { return false; }
};

// a force that fails from `failure_time` on, in one of three ways
class FailingSystem : public LinearElasticSystem {
 public:
  enum class Failure { solver_error, runtime_error, not_a_number };
  FailingSystem(const fem::ElasticBody& body, double failure_time, Failure failure)
      : LinearElasticSystem(body, 0.5, 0.01), m_failure_time(failure_time), m_failure(failure) {}

  void force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
             Eigen::VectorXd& force) const override {
    LinearElasticSystem::force(time, displacement, velocity, force);
    if (time < m_failure_time) return;
    switch (m_failure) {
      case Failure::solver_error: throw SolverError("element 3 inverted");
      case Failure::runtime_error: throw std::runtime_error("a bug in a force contributor");
      case Failure::not_a_number: force[0] = std::numeric_limits<double>::quiet_NaN(); break;
    }
  }

 private:
  double m_failure_time;
  Failure m_failure;
};

// records the latest time at which the force was evaluated
class TimeRecordingSystem : public LinearElasticSystem {
 public:
  using LinearElasticSystem::LinearElasticSystem;
  void force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
             Eigen::VectorXd& force) const override {
    latest_time = std::max(latest_time, time);
    LinearElasticSystem::force(time, displacement, velocity, force);
  }
  mutable double latest_time = -std::numeric_limits<double>::infinity();
};

// load on the tip face ZMAX along x, dyne per node
Eigen::VectorXd tip_load(const fem::ElasticBody& body, double per_node) {
  Eigen::VectorXd full = Eigen::VectorXd::Zero(body.dofs().num_full());
  for (int node : body.mesh().node_sets.at("ZMAX")) full[3 * node] = per_node;
  return body.dofs().restrict(full);
}

Eigen::VectorXd static_solution(const SparseMatrix& stiffness, const Eigen::VectorXd& load) {
  solve::SparseCholesky cholesky;
  cholesky.factorize(stiffness);
  return cholesky.solve(load);
}

double lowest_angular_frequency(const fem::ElasticBody& body) {
  return std::sqrt(solve::lowest_modes(body, 1).eigenvalues[0]);
}

// displacements at the output times
std::vector<Eigen::VectorXd> trajectory(CvodeIntegrator& integrator, const std::vector<double>& times) {
  std::vector<Eigen::VectorXd> result;
  Eigen::VectorXd u, v;
  for (double t : times) {
    integrator.solution_at(t, u, v);
    result.push_back(u);
  }
  return result;
}

std::vector<double> uniform_times(double end, int count) {
  std::vector<double> times;
  for (int i = 1; i <= count; ++i) times.push_back(end * i / count);
  return times;
}

// max over outputs of |u - u_ref|_inf, relative to max |u_ref|_inf
double relative_error(const std::vector<Eigen::VectorXd>& u, const std::vector<Eigen::VectorXd>& reference) {
  double error = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    error = std::max(error, (u[i] - reference[i]).lpNorm<Eigen::Infinity>());
    scale = std::max(scale, reference[i].lpNorm<Eigen::Infinity>());
  }
  return error / scale;
}

void print_stats(const char* label, const IntegratorStats& s, double seconds) {
  std::printf(
      "[ stats    ] %-14s steps %5ld  rhs %6ld  (+%5ld DQ)  setups %4ld  factorizations %4ld  jacobians %4ld  "
      "newton %5ld  conv fails %3ld  err fails %3ld  wall %.4f s\n",
      label, s.steps, s.rhs_evals, s.jacobian_rhs_evals, s.linear_setups, s.factorizations, s.jacobian_evals,
      s.newton_iters, s.newton_conv_fails, s.error_test_fails, seconds);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// the simulated time quoted in "integration failed at t = <time> s: ..."
double quoted_time(const std::string& message) {
  const std::size_t at = message.find("at t = ");
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::stod(message.substr(at + 7));
}

}  // namespace

// (a) undamped free vibration set off by an initial velocity in the two lowest
// modes: the energy stays constant. (A static deflection under a tip load puts
// energy in every mode, which CVODE must then resolve at rtol 1e-8: ~10x the
// steps. BDF of order 3..5 is not stable on the imaginary axis either, so
// roundoff in the undamped higher modes costs some steps.)
TEST(CvodeIntegrator, UndampedFreeVibrationConservesEnergy) {
  const fem::ElasticBody body = make_column(2, 0.3);
  LinearElasticSystem system(body, 0.0, 0.0);
  const solve::Modes modes = solve::lowest_modes(body, 2);
  const double omega = std::sqrt(modes.eigenvalues[0]);
  const double period = 2.0 * pi / omega;
  const double amplitude = 0.5;  // cm, largest displacement of mode 1
  const Eigen::VectorXd phi1 = modes.shapes.col(0) / modes.shapes.col(0).lpNorm<Eigen::Infinity>();
  const Eigen::VectorXd phi2 = modes.shapes.col(1) / modes.shapes.col(1).lpNorm<Eigen::Infinity>();
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(system.size());
  const Eigen::VectorXd v0 = amplitude * (omega * phi1 + 0.1 * std::sqrt(modes.eigenvalues[1]) * phi2);
  const double energy0 = system.energy(u0, v0);

  for (const auto method : {IntegratorOptions::Method::bdf, IntegratorOptions::Method::adams}) {
    IntegratorOptions options;
    options.method = method;
    options.rtol = 1e-8;
    options.atol = 1e-10 * amplitude;
    CvodeIntegrator integrator(system, options);
    integrator.initialize(0.0, u0, v0);
    const auto start = std::chrono::steady_clock::now();
    double drift = 0.0;
    Eigen::VectorXd u, v;
    const int outputs_per_period = 20;
    for (int i = 1; i <= 10 * outputs_per_period; ++i) {
      integrator.solution_at(period * i / outputs_per_period, u, v);
      drift = std::max(drift, std::abs(system.energy(u, v) - energy0) / energy0);
    }
    const char* label = method == IntegratorOptions::Method::bdf ? "bdf reduced" : "adams";
    print_stats(label, integrator.stats(), seconds_since(start));
    std::printf("[ energy   ] %-11s %d DOF, period %.4f s, 10 periods, rtol 1e-8: max relative energy drift %.3e\n",
                label, system.size(), period, drift);
    EXPECT_LT(drift, 1e-5);
  }
}

// (b) the error against a tight reference falls as the tolerance tightens
TEST(CvodeIntegrator, ErrorFallsAsToleranceTightens) {
  const fem::ElasticBody body = make_column(2, 0.3);
  LinearElasticSystem system(body, 0.2, 1e-3);
  const double period = 2.0 * pi / lowest_angular_frequency(body);
  const Eigen::VectorXd u0 = static_solution(system.stiffness(), tip_load(body, 1.0));
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(system.size());
  const double scale = u0.lpNorm<Eigen::Infinity>();
  const std::vector<double> times = uniform_times(period, 10);

  const auto run = [&](IntegratorOptions::Method method, double rtol) {
    IntegratorOptions options;
    options.method = method;
    options.rtol = rtol;
    options.atol = rtol * 1e-2 * scale;
    options.max_num_steps = 1000000;
    CvodeIntegrator integrator(system, options);
    integrator.initialize(0.0, u0, v0);
    const auto start = std::chrono::steady_clock::now();
    auto result = trajectory(integrator, times);
    const double wall = seconds_since(start);
    const IntegratorStats stats = integrator.stats();
    std::printf("[ ladder   ] %-5s rtol %.0e: %6ld steps %7ld rhs  %.3f s",
                method == IntegratorOptions::Method::bdf ? "bdf" : "adams", rtol, stats.steps, stats.rhs_evals, wall);
    return result;
  };

  const auto reference = run(IntegratorOptions::Method::bdf, 1e-11);
  std::printf("  (reference)\n");
  for (const auto method : {IntegratorOptions::Method::bdf, IntegratorOptions::Method::adams}) {
    std::vector<double> errors;
    for (const double rtol : {1e-4, 1e-6, 1e-8}) {
      errors.push_back(relative_error(run(method, rtol), reference));
      std::printf("  error %.3e\n", errors.back());
    }
    EXPECT_LT(errors[1], 0.1 * errors[0]);
    EXPECT_LT(errors[2], 0.1 * errors[1]);
    EXPECT_LT(errors[2], 1e-5);
  }
}

// (c) our reduced Newton solvers, CVODE's dense solver and CVODE's KLU on the
// 2n first-order system (row-scaled by diag(I, M)) give the same trajectory
namespace {

struct SolverRun {
  std::vector<Eigen::VectorXd> trajectory;
  IntegratorStats stats;
  double wall = 0.0;
};

/// The column under an oblique load (no displacement component stays exactly
/// zero by symmetry, which would give CVODE's difference quotients an increment
/// of ~1e-16 cm there), over two periods, with one linear solver.
class SolverComparison : public ::testing::Test {
 protected:
  SolverComparison() : body(make_column(4)), system(body, 0.5, 0.01) {
    system.set_load(body.body_force({-980.0, -300.0, -200.0}));
    times = uniform_times(2.0 * (2.0 * pi / lowest_angular_frequency(body)), 40);
  }
  SolverRun run(IntegratorOptions::LinearSolver solver, const char* label) {
    IntegratorOptions options;
    options.linear_solver = solver;
    options.rtol = rtol;
    options.atol = 1e-8;
    CvodeIntegrator integrator(system, options);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
    integrator.initialize(0.0, zero, zero);
    const auto start = std::chrono::steady_clock::now();
    SolverRun result;
    result.trajectory = trajectory(integrator, times);
    result.wall = seconds_since(start);
    result.stats = integrator.stats();
    print_stats(label, result.stats, result.wall);
    return result;
  }
  const double rtol = 1e-6;
  fem::ElasticBody body;
  LinearElasticSystem system;
  std::vector<double> times;
};

}  // namespace

TEST_F(SolverComparison, ReducedSolverMatchesCvodeDenseSolver) {
  const SolverRun embedded = run(IntegratorOptions::LinearSolver::reduced_embedded, "bdf red.embedded");
  const SolverRun reduced = run(IntegratorOptions::LinearSolver::reduced, "bdf reduced");
  const SolverRun dense = run(IntegratorOptions::LinearSolver::dense, "bdf dense");
  const double difference = relative_error(reduced.trajectory, dense.trajectory);
  const double embedded_difference = relative_error(embedded.trajectory, dense.trajectory);
  std::printf("[ compare  ] %d DOF: relative difference to dense: reduced %.3e, reduced_embedded %.3e; "
              "dense / reduced wall time %.1fx, dense / reduced_embedded %.1fx\n",
              system.size(), difference, embedded_difference, dense.wall / reduced.wall, dense.wall / embedded.wall);
  EXPECT_LT(difference, 100.0 * rtol);
  EXPECT_LT(embedded_difference, 100.0 * rtol);
}

TEST_F(SolverComparison, KluSolverMatchesDenseAndReducedSolvers) {
  const SolverRun klu = run(IntegratorOptions::LinearSolver::klu, "bdf klu");
  const SolverRun reduced = run(IntegratorOptions::LinearSolver::reduced, "bdf reduced");
  const SolverRun dense = run(IntegratorOptions::LinearSolver::dense, "bdf dense");
  const double to_dense = relative_error(klu.trajectory, dense.trajectory);
  const double to_reduced = relative_error(klu.trajectory, reduced.trajectory);
  std::printf("[ compare  ] %d DOF: klu relative difference to dense %.3e, to reduced %.3e\n", system.size(),
              to_dense, to_reduced);
  EXPECT_LT(to_dense, 100.0 * rtol);
  EXPECT_LT(to_reduced, 100.0 * rtol);
  // exact tangents, CVODE's setup heuristics: about the same step sequence as reduced
  EXPECT_NEAR(static_cast<double>(klu.stats.steps), static_cast<double>(reduced.stats.steps), 0.2 * reduced.stats.steps);
  EXPECT_GT(klu.stats.factorizations, 0);
  EXPECT_LE(klu.stats.jacobian_evals, klu.stats.factorizations);
}

// the sparse LU path (non-symmetric tangents) agrees with the Cholesky path
TEST(CvodeIntegrator, SparseLuPathMatchesCholeskyPath) {
  const fem::ElasticBody body = make_column(3);
  LinearElasticSystem symmetric(body, 0.5, 0.01);
  NonSymmetricFlaggedSystem flagged(body, 0.5, 0.01);
  const Eigen::VectorXd load = tip_load(body, 2.0);
  symmetric.set_load(load);
  flagged.set_load(load);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(symmetric.size());
  const std::vector<double> times = uniform_times(5.0, 10);

  CvodeIntegrator cholesky(symmetric);
  cholesky.initialize(0.0, zero, zero);
  CvodeIntegrator lu(flagged);
  lu.initialize(0.0, zero, zero);
  const auto a = trajectory(cholesky, times);
  const auto b = trajectory(lu, times);
  // the same matrices: the same steps, to roundoff
  EXPECT_LT(relative_error(b, a), 1e-8);
  EXPECT_EQ(cholesky.stats().steps, lu.stats().steps);
}

// (d) failures inside force() become SolverError with the simulated time
TEST(CvodeIntegrator, SolverErrorInForceReportsTheTime) {
  const fem::ElasticBody body = make_column(2);
  FailingSystem system(body, 0.3, FailingSystem::Failure::solver_error);
  system.set_load(tip_load(body, 1.0));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
  CvodeIntegrator integrator(system);
  integrator.initialize(0.0, zero, zero);
  Eigen::VectorXd u, v;
  integrator.solution_at(0.25, u, v);  // fine before the failure
  try {
    integrator.solution_at(1.0, u, v);
    FAIL() << "expected SolverError";
  } catch (const SolverError& error) {
    const std::string message = error.what();
    std::printf("[ message  ] %s\n", message.c_str());
    EXPECT_NE(message.find("integration failed at t = "), std::string::npos);
    EXPECT_NE(message.find("element 3 inverted"), std::string::npos);
    const double reached = quoted_time(message);
    EXPECT_GE(reached, 0.25);
    EXPECT_LE(reached, 0.3);
  }
}

TEST(CvodeIntegrator, OtherExceptionInForceIsNestedInSolverError) {
  const fem::ElasticBody body = make_column(2);
  FailingSystem system(body, 0.3, FailingSystem::Failure::runtime_error);
  system.set_load(tip_load(body, 1.0));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
  for (const auto method : {IntegratorOptions::Method::bdf, IntegratorOptions::Method::adams}) {
    IntegratorOptions options;
    options.method = method;
    CvodeIntegrator integrator(system, options);
    integrator.initialize(0.0, zero, zero);
    Eigen::VectorXd u, v;
    try {
      integrator.solution_at(1.0, u, v);
      FAIL() << "expected SolverError";
    } catch (const SolverError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("a bug in a force contributor"), std::string::npos) << message;
      EXPECT_LE(quoted_time(message), 0.3) << message;
      // the original exception travels nested inside
      bool nested_found = false;
      try {
        std::rethrow_if_nested(error);
      } catch (const std::runtime_error& nested) {
        nested_found = std::string(nested.what()) == "a bug in a force contributor";
      }
      EXPECT_TRUE(nested_found);
    }
  }
}

TEST(CvodeIntegrator, NotANumberInForceEndsCleanly) {
  const fem::ElasticBody body = make_column(2);
  FailingSystem system(body, 0.3, FailingSystem::Failure::not_a_number);
  system.set_load(tip_load(body, 1.0));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
  for (const auto solver : {IntegratorOptions::LinearSolver::reduced, IntegratorOptions::LinearSolver::reduced_embedded,
                            IntegratorOptions::LinearSolver::dense, IntegratorOptions::LinearSolver::klu}) {
    IntegratorOptions options;
    options.linear_solver = solver;
    CvodeIntegrator integrator(system, options);
    integrator.initialize(0.0, zero, zero);
    Eigen::VectorXd u, v;
    try {
      integrator.solution_at(1.0, u, v);
      FAIL() << "expected SolverError";
    } catch (const SolverError& error) {
      const std::string message = error.what();
      std::printf("[ message  ] %s\n", message.c_str());
      EXPECT_NE(message.find("not finite"), std::string::npos);
      EXPECT_LE(quoted_time(message), 0.3);
    }
  }
}

// (e) a damped column under suddenly applied gravity settles on K u = f
TEST(CvodeIntegrator, DampedGravityDropSettlesOnStaticSolution) {
  const fem::ElasticBody body = make_column(4);
  const double omega = lowest_angular_frequency(body);
  // mode 1 critically damped by the mass term, higher modes by the stiffness term
  LinearElasticSystem system(body, 2.0 * omega, 0.01);
  const Eigen::VectorXd gravity = body.body_force({-980.0, 0.0, 0.0});
  system.set_load(gravity);
  const Eigen::VectorXd expected = static_solution(system.stiffness(), gravity);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());

  IntegratorOptions options;
  options.rtol = 1e-8;
  options.atol = 1e-10;
  CvodeIntegrator integrator(system, options);
  integrator.initialize(0.0, zero, zero);
  Eigen::VectorXd u, v;
  const double end = 30.0 / omega;
  const auto start = std::chrono::steady_clock::now();
  integrator.solution_at(end, u, v);
  const double wall = seconds_since(start);
  const double error = (u - expected).lpNorm<Eigen::Infinity>() / expected.lpNorm<Eigen::Infinity>();
  print_stats("gravity drop", integrator.stats(), wall);
  std::printf("[ static   ] after %.2f s (%.0f / omega_1): |u - u_static| / |u_static| = %.3e, |v| = %.3e cm/s\n",
              end, end * omega, error, v.lpNorm<Eigen::Infinity>());
  EXPECT_LT(error, 1e-6);
}

// a stop time at a load step is never stepped over; restart continues the run
TEST(CvodeIntegrator, StopTimeAndRestartAtALoadStep) {
  const fem::ElasticBody body = make_column(2);
  TimeRecordingSystem system(body, 0.5, 0.01);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
  CvodeIntegrator integrator(system);
  integrator.initialize(0.0, zero, zero);
  const double step_time = 0.37;
  integrator.set_stop_time(step_time);
  system.set_load(tip_load(body, 1.0));
  Eigen::VectorXd u, v;
  for (double t : {0.1, 0.2, 0.3, step_time}) integrator.solution_at(t, u, v);
  EXPECT_LE(system.latest_time, step_time);
  EXPECT_NEAR(integrator.current_time(), step_time, 1e-12);
  EXPECT_THROW(integrator.set_stop_time(0.2), std::invalid_argument);

  // the load doubles at the step
  const long steps_before = integrator.stats().steps;
  system.set_load(tip_load(body, 2.0));
  integrator.reinitialize(step_time, u, v);
  integrator.solution_at(1.0, u, v);
  EXPECT_GT(integrator.stats().steps, steps_before);  // stats keep accumulating
  EXPECT_GE(integrator.current_time(), 1.0);
  EXPECT_THROW(integrator.solution_at(0.5, u, v), std::invalid_argument);  // outputs in increasing order
}

TEST(CvodeIntegrator, InitialStateIsReturnedAtTheStartTime) {
  const fem::ElasticBody body = make_column(1);
  LinearElasticSystem system(body, 0.0, 0.0);
  const Eigen::VectorXd u0 = Eigen::VectorXd::LinSpaced(system.size(), 0.0, 1e-3);
  const Eigen::VectorXd v0 = Eigen::VectorXd::Constant(system.size(), 2e-3);
  CvodeIntegrator integrator(system);
  integrator.initialize(0.5, u0, v0);
  Eigen::VectorXd u, v;
  integrator.solution_at(0.5, u, v);
  EXPECT_EQ(u, u0);
  EXPECT_EQ(v, v0);
  EXPECT_THROW(integrator.initialize(0.0, Eigen::VectorXd::Zero(3), v0), std::invalid_argument);
}
