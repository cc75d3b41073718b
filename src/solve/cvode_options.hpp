#pragma once
/// @file cvode_options.hpp
/// IntegratorOptions handed to CVODE: tolerances and step controls, and the
/// Newton matrix refresh rules of a matrix-based linear solver. A setting
/// left at zero keeps CVODE's own default.
///
/// Internal to myofem::solve (CVODE memory is the opaque CVodeCreate block).

#include <sundials/sundials_context.h>

#include "util/integrator_options.hpp"

namespace myofem::solve {

/// Tolerances (scalar, or per entry of y = [u; v] when atol_velocity or
/// atol_scale is set), the nonlinear convergence coefficient and iteration
/// limit, max step, max order, stability limit detection (BDF), initial step.
/// @param[in] size n, so that y has 2n entries
/// Throws std::invalid_argument when atol_scale has neither 0 nor n entries,
/// SolverError when CVODE refuses a value.
void apply_integrator_options(void* cvode_memory, const IntegratorOptions& options, int size, SUNContext context);

/// max_steps_between_setups, max_steps_between_jacobians and
/// max_gamma_change, for a matrix-based solver (the reduced embedded solver
/// applies them itself).
void apply_setup_frequencies(void* cvode_memory, const IntegratorOptions& options);

}  // namespace myofem::solve
