#pragma once
/// @file cvode_integrator.hpp
/// Time integration of the semi-discrete equations of motion
/// \f[ M \ddot u = f(t, u, \dot u) \f]
/// (SecondOrderSystem) with SUNDIALS CVODE, on the first-order state
/// \f$ y = [u; v] \f$ (2n entries: cm, then cm/s):
/// \f[ \dot u = v, \qquad \dot v = M^{-1} f(t, u, v), \f]
/// with M constant and consistent (not diagonal), factorised once.
///
/// Stiff scenes: BDF with Newton. The Newton systems \f$ (I - \gamma J) x = b \f$,
/// \f$ J = [[0, I], [-M^{-1} K, -M^{-1} D]] \f$ with K = -df/du, D = -df/dv,
/// reduce to one n x n sparse system
/// \f[ (M + \gamma D + \gamma^2 K) x_v = M b_v - \gamma K b_u, \qquad x_u = b_u + \gamma x_v, \f]
/// factorised by CHOLMOD (symmetric tangents) or sparse LU, and reused over
/// steps. A dense path (CVODE's own dense LU on the 2n system with its
/// difference-quotient Jacobian) exists to cross-check small systems.
/// Non-stiff scenes: Adams with fixed-point iteration, no linear solver.
///
/// Output comes from CVODE's dense output (interpolation) at the requested
/// times; steps are never forced to land on them. Known discontinuities (an
/// activation step) are handled by the caller with set_stop_time and
/// reinitialize.

#include <Eigen/Core>

#include <memory>

#include "solve/second_order_system.hpp"

namespace myofem::solve {

struct IntegratorOptions {
  enum class Method {
    bdf,    ///< variable-order BDF (1..5) with Newton: stiff problems
    adams,  ///< Adams-Moulton (1..12) with fixed-point iteration: non-stiff problems
  };
  Method method = Method::bdf;

  enum class LinearSolver {
    /// our n x n reduced Newton solver (sparse) as a matrix-embedded
    /// SUNLinearSolver. CVODE 6.4 never sets such a solver up: it refreshes
    /// tangents and factorisation itself by CVODE's rules (every 20 steps,
    /// gamma change > 30%, after a failure). CVODE also resets its Newton
    /// rate estimate every step then: ~1.5-1.7 Newton iterations a step where
    /// reduced_direct needs ~1.2 (linear elastic columns, rtol 1e-6).
    reduced,
    /// the same reduced solver as a "direct" SUNLinearSolver over a data-less
    /// SUNMatrix, set up through CVodeSetLinSysFn: CVODE decides the setups,
    /// keeps its Newton rate estimate (~1.1-1.2 iterations a step), retries a
    /// stale-Jacobian failure without cutting the step, scales for gamma.
    reduced_direct,
    /// CVODE's SUNDenseMatrix + SUNLinSol_Dense on the 2n system with CVODE's
    /// difference-quotient Jacobian (small systems, cross-checks)
    dense,
    /// the same dense LU with the exact Jacobian from tangents() (CVodeSetJacFn):
    /// small dense systems, such as a ProjectedSystem's 2r reduced state
    dense_tangents,
    /// reduced_direct's n x n Newton system M + gamma D + gamma^2 K, factorised
    /// densely (Eigen's Cholesky, or LU when not symmetric): small dense
    /// systems (a ProjectedSystem), an eighth of dense_tangents' 2n x 2n LU
    dense_reduced,
    /// CVODE's SUNLinSol_KLU (sparse LU) on the 2n first-order system in a
    /// SUNSparseMatrix, filled with the exact tangents through
    /// CVodeSetLinSysFn; the second block row is multiplied by M to keep it
    /// sparse (FirstOrderNewtonMatrix). CVODE decides the setups, as for
    /// reduced_direct; a baseline for the reduced solver's speed.
    klu,
  };
  /// Used by bdf only (adams needs no linear solver).
  LinearSolver linear_solver = LinearSolver::reduced;

  double rtol = 1e-6;  ///< relative tolerance
  double atol = 1e-8;  ///< absolute tolerance, cm (u) and cm/s (v) alike
  double max_step = 0.0;      ///< s, 0 = no limit
  double initial_step = 0.0;  ///< s, 0 = CVODE's estimate
  /// Most internal steps within one solution_at call.
  long max_num_steps = 100000;
  /// Highest order, 0 = CVODE's default (5 for bdf, 12 for adams). BDF of
  /// order 3..5 is unstable for weakly damped modes near the imaginary axis;
  /// max_order = 2 (A-stable BDF2) or stability_limit_detection help there.
  int max_order = 0;
  /// CVODE's BDF stability limit detection (CVodeSetStabLimDet), bdf only.
  bool stability_limit_detection = false;

  /// Absolute tolerance of the velocities, cm/s; 0 = atol. An error of
  /// atol / T in a velocity moves a node by atol in a time T, so
  /// atol_velocity = atol / T weighs both alike on the time scale T of the
  /// motion (CVodeSVtolerances).
  double atol_velocity = 0.0;
  /// Per-DOF factors on the absolute tolerances (n entries, > 0): DOF i's
  /// displacement gets atol * atol_scale[i] and its velocity atol_velocity
  /// (or atol) times the same. Empty: 1 for all. For coordinates whose unit
  /// moves the nodes by different amounts (a reduced basis' modes).
  Eigen::VectorXd atol_scale;

  // When the Newton matrix is rebuilt (bdf; 0 = CVODE's defaults). Fewer
  // setups trade factorisations for Newton iterations on a stale matrix;
  // accuracy is unaffected (Newton still converges to the same test).
  long max_steps_between_setups = 0;     ///< CVodeSetLSetupFrequency (20)
  long max_steps_between_jacobians = 0;  ///< CVodeSetJacEvalFrequency (51)
  double max_gamma_change = 0.0;         ///< CVodeSetDeltaGammaMaxLSetup (0.3): relative change of gamma forcing a setup
  double nonlinear_convergence_coefficient = 0.0;  ///< CVodeSetNonlinConvCoef (0.1)
  int max_nonlinear_iterations = 0;      ///< CVodeSetMaxNonlinIters (3)

  /// Non-symmetric tangents (force-velocity: the fiber velocity depends on
  /// the fiber direction): factorise the symmetric part of the Newton
  /// matrix by Cholesky (an approximate Jacobian: Newton takes a few more
  /// iterations, the solution and its error test are the same) instead of
  /// the exact matrix by sparse LU. Falls back to LU if it is not positive
  /// definite.
  bool symmetric_newton_matrix = false;
};

/// Cumulative counters since initialize(), summed over reinitialize() restarts.
struct IntegratorStats {
  long steps = 0;             ///< internal steps
  long rhs_evals = 0;         ///< RHS evaluations by the integrator (each: one force() and one M solve)
  long linear_setups = 0;     ///< Newton matrix setups (reduced: refills of M + gamma D + gamma^2 K)
  long newton_iters = 0;      ///< nonlinear iterations (Newton; fixed-point for adams)
  long newton_conv_fails = 0; ///< nonlinear solver convergence failures
  long error_test_fails = 0;  ///< local error test failures
  long factorizations = 0;    ///< numeric factorisations of the Newton matrix
  long jacobian_evals = 0;    ///< reduced: tangents() calls; dense: difference-quotient Jacobians
  long jacobian_rhs_evals = 0;///< dense only: RHS evaluations spent on difference quotients
  double last_step = 0.0;     ///< size of the last successful step, s
  long stability_order_reductions = 0;  ///< BDF orders cut by stability limit detection (when on)
};

/// Adds the counters to the profile (cvode.steps, cvode.rhs_evals, ...), when profiling is on.
void record_in_profile(const IntegratorStats& stats);

class CvodeIntegrator {
 public:
  /// @param[in] system the equations; only a reference is kept: `system`
  ///            must outlive the integrator and not change its size or mass
  /// @param[in] options copied
  /// Factorises the mass matrix (throws SolverError when it is not positive
  /// definite). CVODE itself is created by initialize().
  explicit CvodeIntegrator(const SecondOrderSystem& system, const IntegratorOptions& options = {});
  ~CvodeIntegrator();
  /// Movable (CVODE's callbacks refer to the heap state, not to this object);
  /// a moved-from integrator may only be destroyed or assigned to.
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// Starts the integration at t0 (CVodeInit); on an initialised integrator
  /// this is reinitialize(). Resets the stats.
  /// @param[in] t0 s
  /// @param[in] u0 n, cm
  /// @param[in] v0 n, cm/s
  void initialize(double t0, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0);

  /// Restarts from a new state at time t (CVodeReInit: order 1, new step
  /// size; the stats keep accumulating). Use it after a discontinuity in
  /// the loading, e.g. at an activation step reached with set_stop_time.
  /// @param[in] t s, any value (usually the time reached)
  /// @param[in] u n, cm
  /// @param[in] v n, cm/s
  void reinitialize(double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v);

  /// CVODE never steps past t_stop (CVodeSetStopTime): put it at a known
  /// discontinuity of the loading. Must lie ahead of current_time(). Once the
  /// integration reaches it, it is cleared (as CVODE 6.4 clears it); it
  /// survives reinitialize().
  /// @param[in] t_stop s
  void set_stop_time(double t_stop);

  /// The solution at time t by CVODE's dense output (CVodeGetDky). Advances
  /// only when t lies beyond the time reached, by CVODE's own step sequence
  /// (CV_ONE_STEP calls: steps are never forced onto t and overshoot it,
  /// unless a stop time is in the way). Output times must not decrease, nor
  /// lie beyond the stop time.
  /// Throws SolverError when CVODE fails, with the simulated time reached and
  /// the cause ("integration failed at t = 0.0123 s: CV_CONV_FAILURE (...)"),
  /// including the last SolverError the system threw; also when the steps
  /// stall (|h| < 1e-13 |t|, the system rejecting every state ahead) or
  /// exceed max_num_steps. An exception other than SolverError from the
  /// system is nested in it (std::rethrow_if_nested).
  /// @param[in] t s
  /// @param[out] u n, cm (resized)
  /// @param[out] v n, cm/s (resized)
  void solution_at(double t, Eigen::VectorXd& u, Eigen::VectorXd& v);

  /// The time CVODE's internal steps have reached, s (>= the last output time).
  double current_time() const;

  IntegratorStats stats() const;
  const IntegratorOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace myofem::solve
