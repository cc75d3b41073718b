#pragma once
/// @file newton_equilibrium.hpp
/// Static equilibrium f(t, u, 0) = 0 of a SecondOrderSystem by Newton's
/// method with a backtracking line search on the residual norm. Load
/// stepping is the caller's: solve a sequence of systems, each from the last
/// solution (see experiments).

#include <Eigen/Core>

#include <vector>

#include "solve/second_order_system.hpp"

namespace myofem::solve {

struct NewtonOptions {
  int max_iterations = 60;
  /// converged when |du|_inf <= step_tolerance (1 + |u|_inf) ...
  double step_tolerance = 1e-11;
  /// ... or |f|_2 <= force_tolerance * force_scale
  double force_tolerance = 1e-10;
  /// dyne; forces below force_tolerance * force_scale count as zero
  double force_scale = 1.0;
  /// When the line search can no longer reduce the residual (a singular
  /// tangent, e.g. fibers in series on the descending limb), a residual
  /// below stall_tolerance * force_scale is accepted instead of failing.
  double stall_tolerance = 0.0;
  /// Free DOFs kept at their initial values: their rows and columns of the
  /// tangent become the identity's (scaled) and their residual zero. For
  /// motions nothing resists and nothing pushes (a body sliding on a
  /// frictionless floor), which would leave the tangent singular.
  std::vector<int> held_dofs;
};

/// Applies options.held_dofs to a tangent (same pattern, values only) and
/// its residual.
void hold_dofs(const std::vector<int>& held_dofs, SparseMatrix& tangent, Eigen::VectorXd& residual);
/// The residual alone.
void hold_dofs(const std::vector<int>& held_dofs, Eigen::VectorXd& residual);

struct NewtonResult {
  Eigen::VectorXd displacement;  ///< free DOFs, cm
  int iterations = 0;
  double residual_norm = 0.0;    ///< |f|_2, dyne
  bool stalled = false;          ///< accepted under stall_tolerance
};

/// Solves f(time, u, 0) = 0 from `initial`. The tangent -df/du is
/// factorised by sparse LU (it may be indefinite on the descending limb of
/// the force-length curve). Throws SolverError when it does not converge.
NewtonResult solve_equilibrium(const SecondOrderSystem& system, double time, const Eigen::VectorXd& initial,
                               const NewtonOptions& options = {});

}  // namespace myofem::solve
