#pragma once
/// @file integrator_options.hpp
/// CVODE's options (solve/cvode_integrator.hpp), as the scene's [simulation]
/// table sets them: one struct with one default per option, held by
/// scene::SimulationSettings and handed to the integrator as it is. Plain
/// data here, below both, so that the scene parser needs no solver.

#include <Eigen/Core>

#include "util/choices.hpp"
#include "util/settings_fields.hpp"

namespace myofem {

struct IntegratorOptions {
  /// [simulation] method
  enum class Method {
    bdf,    ///< variable-order BDF (1..5) with Newton: stiff problems
    adams,  ///< Adams-Moulton (1..12) with fixed-point iteration: non-stiff problems
  };
  Method method = Method::bdf;

  /// [simulation] linear_solver
  enum class LinearSolver {
    /// our n x n reduced Newton solver (sparse) as a "direct"
    /// SUNLinearSolver over a data-less SUNMatrix, set up through
    /// CVodeSetLinSysFn: CVODE decides the setups, keeps its Newton rate
    /// estimate (~1.1-1.2 iterations a step), retries a stale-Jacobian
    /// failure without cutting the step, scales for gamma.
    reduced,
    /// the same reduced solver as a matrix-embedded SUNLinearSolver. CVODE
    /// 6.4 never sets such a solver up: it refreshes tangents and
    /// factorisation itself by CVODE's rules (every 20 steps, gamma change >
    /// 30%, after a failure). CVODE also resets its Newton rate estimate
    /// every step then: ~1.5-1.7 Newton iterations a step where `reduced`
    /// needs ~1.2 (linear elastic columns, rtol 1e-6).
    reduced_embedded,
    /// CVODE's SUNDenseMatrix + SUNLinSol_Dense on the 2n system with CVODE's
    /// difference-quotient Jacobian (small systems, cross-checks)
    dense,
    /// the same dense LU with the exact Jacobian from tangents()
    /// (CVodeSetJacFn). No scene word: model::Dynamics picks it for a
    /// reduced model's small dense 2r state when the scene asks for `dense`.
    dense_tangents,
    /// `reduced`'s n x n Newton system M + gamma D + gamma^2 K, factorised
    /// densely (Eigen's Cholesky, or LU when not symmetric), an eighth of
    /// dense_tangents' 2n x 2n LU. No scene word: model::Dynamics picks it
    /// for a reduced model's small dense state.
    dense_reduced,
    /// CVODE's SUNLinSol_KLU (sparse LU) on the 2n first-order system in a
    /// SUNSparseMatrix, filled with the exact tangents through
    /// CVodeSetLinSysFn; the second block row is multiplied by M to keep it
    /// sparse (FirstOrderNewtonMatrix). CVODE decides the setups, as for
    /// `reduced`; a baseline for the reduced solver's speed.
    klu,
  };
  /// Used by bdf only (adams needs no linear solver).
  LinearSolver linear_solver = LinearSolver::reduced;

  double rtol = 1e-6;  ///< relative tolerance
  double atol = 1e-8;  ///< absolute tolerance, cm (u) and cm/s (v) alike
  double max_step = 0.0;      ///< s, 0 = no limit
  double initial_step = 0.0;  ///< s, 0 = CVODE's estimate
  /// Most internal steps within one solution_at call (between two outputs).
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
  /// moves the nodes by different amounts (a reduced basis' modes). No
  /// scene key: the model sets it (derived from [reduction]).
  Eigen::VectorXd atol_scale;
  /// CVODE's vector arithmetic by our own compiled kernels
  /// (solve/vector_kernels.hpp) instead of the SUNDIALS library's, which
  /// Debian builds without optimisation. No scene key; on for every model
  /// (the full frog clip 22% faster, a reduced one's small dense steps a
  /// third); off only to compare against the library's own.
  bool own_vector_kernels = true;

  // When the Newton matrix is rebuilt (bdf; 0 = CVODE's defaults). Fewer
  // setups trade factorisations for Newton iterations on a stale matrix;
  // accuracy is unaffected (Newton still converges to the same test).
  long max_steps_between_setups = 0;     ///< CVodeSetLSetupFrequency (20)
  long max_steps_between_jacobians = 0;  ///< CVodeSetJacEvalFrequency (51)
  double max_gamma_change = 0.0;         ///< CVodeSetDeltaGammaMaxLSetup (0.3): relative change of gamma forcing a setup
  double nonlinear_convergence_coefficient = 0.0;  ///< CVodeSetNonlinConvCoef (0.1)
  /// [simulation] max_newton_iterations: most Newton iterations (adams:
  /// fixed-point iterations) per step before CVODE calls it a convergence
  /// failure and retries with a fresh matrix or a smaller step;
  /// CVodeSetMaxNonlinIters, 0 = CVODE's 3.
  int max_newton_iterations = 0;

  /// [simulation] newton_matrix: what the reduced solver factorises when
  /// the tangents are not symmetric (force-velocity: the fiber velocity
  /// depends on the fiber direction).
  enum class NewtonMatrix {
    /// the symmetric part of the Newton matrix, by Cholesky (an approximate
    /// Jacobian: Newton takes a few more iterations, the solution and its
    /// error test are the same); falls back to LU if it is not positive
    /// definite. Measured: the same steps and error, 23% less CPU at 4515 DOF.
    symmetric,
    /// the exact matrix, by sparse LU
    exact,
  };
  NewtonMatrix newton_matrix = NewtonMatrix::symmetric;
};

constexpr auto choices_of(IntegratorOptions::Method) {
  using M = IntegratorOptions::Method;
  return Choices<M, 2>{{{{M::bdf, "bdf"}, {M::adams, "adams"}}}};
}

/// The scene's words; dense_tangents and dense_reduced have none (the model's own choices).
constexpr auto choices_of(IntegratorOptions::LinearSolver) {
  using L = IntegratorOptions::LinearSolver;
  return Choices<L, 4>{{{{L::reduced, "reduced"}, {L::reduced_embedded, "reduced_embedded"}, {L::klu, "klu"},
                         {L::dense, "dense"}}}};
}

constexpr auto choices_of(IntegratorOptions::NewtonMatrix) {
  using N = IntegratorOptions::NewtonMatrix;
  return Choices<N, 2>{{{{N::exact, "exact"}, {N::symmetric, "symmetric"}}}};
}

/// The fields in the order the trajectory fingerprint hashes them.
template <class Options, class Visitor, if_settings<Options, IntegratorOptions> = 0>
void visit_fields(Options& o, Visitor&& visit) {
  using R = FieldRole;
  visit("rtol", o.rtol, R::trajectory);
  visit("atol", o.atol, R::trajectory);
  visit("max_step", o.max_step, R::trajectory);
  visit("max_num_steps", o.max_num_steps, R::trajectory);
  visit("method", o.method, R::trajectory);
  visit("linear_solver", o.linear_solver, R::trajectory);
  visit("atol_velocity", o.atol_velocity, R::trajectory);
  visit("atol_scale", o.atol_scale, R::derived);
  visit("own_vector_kernels", o.own_vector_kernels, R::derived);
  visit("newton_matrix", o.newton_matrix, R::trajectory);
  visit("max_steps_between_setups", o.max_steps_between_setups, R::trajectory);
  visit("max_steps_between_jacobians", o.max_steps_between_jacobians, R::trajectory);
  visit("max_gamma_change", o.max_gamma_change, R::trajectory);
  visit("max_order", o.max_order, R::added_later);
  visit("stability_limit_detection", o.stability_limit_detection, R::added_later);
  visit("initial_step", o.initial_step, R::added_later);
  visit("nonlinear_convergence_coefficient", o.nonlinear_convergence_coefficient, R::added_later);
  visit("max_newton_iterations", o.max_newton_iterations, R::added_later);
}

}  // namespace myofem
