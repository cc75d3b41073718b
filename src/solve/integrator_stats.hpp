#pragma once
/// @file integrator_stats.hpp
/// The integrator's counters (what --stats prints), and how they are read
/// from CVODE.

#include "solve/step_orders.hpp"

namespace myofem::solve {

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
  StepOrderCounts steps_at_order{};     ///< the steps by the order they were taken at (step_orders.hpp)
};

/// Adds the counters to the profile (cvode.steps, cvode.rhs_evals, ...), when profiling is on.
void record_in_profile(const IntegratorStats& stats);

/// Adds CVODE's own counters since its last (re)start to `counters` and sets
/// last_step. The linear solver's (setups, factorisations, Jacobians) only
/// when CVODE's dense solver counts them (`dense`); BDF order reductions only
/// when stability limit detection is on (`stability_limit_detection`).
/// @param cvode_memory the opaque CVodeCreate block
void add_cvode_counters(void* cvode_memory, bool dense, bool stability_limit_detection, IntegratorStats& counters);

}  // namespace myofem::solve
