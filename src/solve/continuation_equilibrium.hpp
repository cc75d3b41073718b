#pragma once
/// @file continuation_equilibrium.hpp
/// Static equilibrium f(t, u, 0) = 0 where Newton from the start cannot
/// begin: a body held only by tendons that are slack at rest has a singular
/// tangent there (six free rigid motions). Pseudo-transient continuation
/// (switched evolution relaxation in the mass metric): steps (K + mu M) du = f,
/// mu shrinking as the residual falls (slowly while it stays flat) and
/// growing when it rises, so it
/// moves like an overdamped fall at first and becomes Newton near the
/// equilibrium; finished by solve_equilibrium.

#include <Eigen/Core>

#include "solve/newton_equilibrium.hpp"
#include "solve/second_order_system.hpp"

namespace myofem::solve {

/// Throws SolverError when it does not converge in `max_steps` steps.
NewtonResult solve_equilibrium_by_continuation(const SecondOrderSystem& system, double time,
                                               const Eigen::VectorXd& initial, const NewtonOptions& options,
                                               int max_steps = 2000);

}  // namespace myofem::solve
