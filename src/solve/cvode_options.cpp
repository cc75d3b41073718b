#include "solve/cvode_options.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>

#include <stdexcept>

#include "solve/sundials_handles.hpp"

namespace myofem::solve {

void apply_integrator_options(void* memory, const IntegratorOptions& options, int size, SUNContext context) {
  const long length = 2L * size;
  const bool bdf = options.method == IntegratorOptions::Method::bdf;
  if (options.atol_scale.size() > 0 && options.atol_scale.size() != size)
    throw std::invalid_argument("CvodeIntegrator: atol_scale must have size() entries");
  if (options.atol_velocity > 0.0 || options.atol_scale.size() > 0) {
    // u and v in their own units: CVODE copies the vector
    const SunVector atol = make_serial_vector(length, context);
    auto weights = serial_view(atol.get());
    weights.head(size).setConstant(options.atol);
    weights.tail(size).setConstant(options.atol_velocity > 0.0 ? options.atol_velocity : options.atol);
    if (options.atol_scale.size() > 0) {
      weights.head(size).array() *= options.atol_scale.array();
      weights.tail(size).array() *= options.atol_scale.array();
    }
    check_sundials(CVodeSVtolerances(memory, options.rtol, atol.get()), "CVodeSVtolerances");
  } else {
    check_sundials(CVodeSStolerances(memory, options.rtol, options.atol), "CVodeSStolerances");
  }
  if (options.nonlinear_convergence_coefficient > 0.0)
    check_sundials(CVodeSetNonlinConvCoef(memory, options.nonlinear_convergence_coefficient),
                   "CVodeSetNonlinConvCoef");
  if (options.max_newton_iterations > 0)
    check_sundials(CVodeSetMaxNonlinIters(memory, options.max_newton_iterations), "CVodeSetMaxNonlinIters");
  if (options.max_step > 0.0) check_sundials(CVodeSetMaxStep(memory, options.max_step), "CVodeSetMaxStep");
  if (options.max_order > 0) check_sundials(CVodeSetMaxOrd(memory, options.max_order), "CVodeSetMaxOrd");
  if (bdf && options.stability_limit_detection)
    check_sundials(CVodeSetStabLimDet(memory, SUNTRUE), "CVodeSetStabLimDet");
  if (options.initial_step > 0.0)
    check_sundials(CVodeSetInitStep(memory, options.initial_step), "CVodeSetInitStep");
}

void apply_setup_frequencies(void* memory, const IntegratorOptions& options) {
  if (options.max_steps_between_setups > 0)
    check_sundials(CVodeSetLSetupFrequency(memory, options.max_steps_between_setups), "CVodeSetLSetupFrequency");
  if (options.max_steps_between_jacobians > 0)
    check_sundials(CVodeSetJacEvalFrequency(memory, options.max_steps_between_jacobians),
                   "CVodeSetJacEvalFrequency", SundialsFlagTable::cvode_linear_solver);
  if (options.max_gamma_change > 0.0)
    check_sundials(CVodeSetDeltaGammaMaxLSetup(memory, options.max_gamma_change), "CVodeSetDeltaGammaMaxLSetup");
}

}  // namespace myofem::solve
