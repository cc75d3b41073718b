#include "solve/integrator_stats.hpp"

#include <iterator>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>

#include "solve/sundials_handles.hpp"
#include "util/profiler.hpp"

namespace myofem::solve {

void add_cvode_counters(void* memory, bool dense, bool stability_limit_detection, IntegratorStats& counters) {
  long value = 0;
  check_sundials(CVodeGetNumSteps(memory, &value), "CVodeGetNumSteps");
  counters.steps += value;
  check_sundials(CVodeGetNumRhsEvals(memory, &value), "CVodeGetNumRhsEvals");
  counters.rhs_evals += value;
  check_sundials(CVodeGetNumNonlinSolvIters(memory, &value), "CVodeGetNumNonlinSolvIters");
  counters.newton_iters += value;
  check_sundials(CVodeGetNumNonlinSolvConvFails(memory, &value), "CVodeGetNumNonlinSolvConvFails");
  counters.newton_conv_fails += value;
  check_sundials(CVodeGetNumErrTestFails(memory, &value), "CVodeGetNumErrTestFails");
  counters.error_test_fails += value;
  if (dense) {
    check_sundials(CVodeGetNumLinSolvSetups(memory, &value), "CVodeGetNumLinSolvSetups");
    counters.linear_setups += value;
    counters.factorizations += value;  // each dense setup is one LU
    check_sundials(CVodeGetNumJacEvals(memory, &value), "CVodeGetNumJacEvals",
                   SundialsFlagTable::cvode_linear_solver);
    counters.jacobian_evals += value;
    check_sundials(CVodeGetNumLinRhsEvals(memory, &value), "CVodeGetNumLinRhsEvals",
                   SundialsFlagTable::cvode_linear_solver);
    counters.jacobian_rhs_evals += value;
  }
  if (stability_limit_detection) {
    check_sundials(CVodeGetNumStabLimOrderReds(memory, &value), "CVodeGetNumStabLimOrderReds");
    counters.stability_order_reductions += value;
  }
  double last_step = 0.0;
  check_sundials(CVodeGetLastStep(memory, &last_step), "CVodeGetLastStep");
  counters.last_step = last_step;
}

void record_in_profile(const IntegratorStats& stats) {
  profile::add_count("cvode.steps", stats.steps);
  profile::add_count("cvode.rhs_evals", stats.rhs_evals);
  profile::add_count("cvode.linear_setups", stats.linear_setups);
  profile::add_count("cvode.factorizations", stats.factorizations);
  profile::add_count("cvode.jacobian_evals", stats.jacobian_evals);
  profile::add_count("cvode.newton_iters", stats.newton_iters);
  profile::add_count("cvode.newton_conv_fails", stats.newton_conv_fails);
  profile::add_count("cvode.error_test_fails", stats.error_test_fails);
  static constexpr const char* order_names[] = {
      nullptr, "cvode.steps_at_order_1", "cvode.steps_at_order_2", "cvode.steps_at_order_3", "cvode.steps_at_order_4",
      "cvode.steps_at_order_5", "cvode.steps_at_order_6", "cvode.steps_at_order_7", "cvode.steps_at_order_8",
      "cvode.steps_at_order_9", "cvode.steps_at_order_10", "cvode.steps_at_order_11", "cvode.steps_at_order_12"};
  static_assert(std::size(order_names) == std::tuple_size<StepOrderCounts>::value);
  for (std::size_t order = 1; order < stats.steps_at_order.size(); ++order)
    if (stats.steps_at_order[order] > 0) profile::add_count(order_names[order], stats.steps_at_order[order]);
  if (stats.stability_order_reductions > 0)
    profile::add_count("cvode.stability_order_reductions", stats.stability_order_reductions);
}

}  // namespace myofem::solve
