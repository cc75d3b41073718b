#pragma once
/// @file reduced_newton_solver.hpp
/// BDF's Newton systems on y = [u; v], (I - gamma J) x = b with
/// J = [[0, I], [-M^-1 K, -M^-1 D]], through one n x n system
/// (M + gamma D + gamma^2 K) x_v = M b_v - gamma K b_u, x_u = b_u + gamma x_v:
/// CHOLMOD (symmetric tangents, or their symmetric part), sparse LU, or
/// Eigen's dense factorisations (dense_reduced). How CVODE calls it is
/// reduced_linear_solver.hpp's business.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseLU>

#include "solve/second_order_system.hpp"
#include "solve/sparse_cholesky.hpp"
#include "util/integrator_options.hpp"

namespace myofem::solve {

class ReducedNewtonSolver {
 public:
  /// @param mass_cholesky mass factorised: the Newton matrix has its pattern
  /// and takes its analysis
  ReducedNewtonSolver(const SecondOrderSystem& system, const SparseMatrix& mass, const SparseCholesky& mass_cholesky,
                      const IntegratorOptions& options);

  /// Forgets the factorisation and the counters' reference points: CVODE
  /// restarted (its step and failure counters start again from zero).
  void restart();
  /// The next solve evaluates tangents and factorises (SUNLinSolSetup).
  void request_setup() { m_have_tangents = false; }

  /// Refreshes the factorisation when CVODE's heuristics would (MSBP,
  /// CVLS_MSBJ and DGMAX_LSETUP): CVODE 6.4 never calls the setup of a
  /// matrix-embedded linear solver, so the embedded form applies them itself.
  /// @param cvode_memory the CVODE block whose counters it reads
  void update(void* cvode_memory, double gamma);

  /// x = (I - gamma J)^-1 b with the factorised gamma, scaled for CVODE's
  /// current gamma as CVODE scales its own stale matrix-based solves for BDF
  /// (it does not for matrix-embedded solvers).
  /// @param[in] b 2n, may alias x
  /// @param[in] gamma CVODE's current gamma, s
  /// @param[out] x 2n
  void solve(const Eigen::Map<Eigen::VectorXd>& b, double gamma, Eigen::Map<Eigen::VectorXd>& x);

  void reset_counters() { m_num_setups = m_num_factorizations = m_num_tangent_evaluations = 0; }
  long num_setups() const { return m_num_setups; }
  long num_factorizations() const { return m_num_factorizations; }
  long num_tangent_evaluations() const { return m_num_tangent_evaluations; }
  /// gamma of the factorised matrix, s
  double factorized_gamma() const { return m_gamma; }

  /// K and D at the state y = [u; v] (2n) and time (s).
  void evaluate_tangents(double time, const Eigen::Map<Eigen::VectorXd>& state);

  /// Factorises M + gamma D + gamma^2 K with the last tangents: Cholesky
  /// sums it where it gathers the entries it reads, LU assembles it.
  /// Throws SolverError when the matrix is singular.
  void factorize(double gamma);

 private:
  /// Dense: A = M + g D + g^2 K (or its symmetric part) by Eigen's Cholesky,
  /// LU when not symmetric or not positive definite.
  void factorize_dense(double gamma);

  const SecondOrderSystem& m_system;
  const SparseMatrix& m_mass;
  int m_size;
  SparseMatrix m_stiffness;      // K = -df/du at the last tangent evaluation, mass()'s pattern
  SparseMatrix m_damping;        // D = -df/dv, likewise
  SparseMatrix m_newton_matrix;  // M + gamma D + gamma^2 K, likewise, for LU only (empty until then)
  SparseCholesky m_cholesky;
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> m_lu;
  bool m_symmetrize;  // Cholesky of the symmetric part of a non-symmetric matrix
  bool m_use_lu;
  bool m_dense;       // dense_reduced: Eigen's dense factorisations
  // dense_reduced: M, K and D as dense matrices (the tangents copied once per
  // evaluation), so that each of the many solves is one dense product and the
  // factorisations allocate nothing; M = I skips its product
  Eigen::MatrixXd m_dense_mass, m_dense_stiffness, m_dense_damping;
  bool m_identity_mass = false;
  Eigen::MatrixXd m_dense_matrix;
  Eigen::LLT<Eigen::MatrixXd> m_dense_cholesky;
  Eigen::PartialPivLU<Eigen::MatrixXd> m_dense_lu;
  long m_steps_between_setups;
  long m_steps_between_tangents;
  double m_gamma_change;
  bool m_lu_analysed = false;
  bool m_have_tangents = false;
  bool m_have_factorization = false;
  double m_gamma = 1.0;  // gamma of the factorised matrix
  long m_steps_at_setup = 0;
  long m_steps_at_tangents = 0;
  long m_conv_fails_at_setup = 0;
  long m_error_fails_at_setup = 0;
  long m_num_setups = 0;
  long m_num_factorizations = 0;
  long m_num_tangent_evaluations = 0;
  // scratch, n each
  Eigen::VectorXd m_u, m_v, m_rhs, m_x_v;
};

}  // namespace myofem::solve
