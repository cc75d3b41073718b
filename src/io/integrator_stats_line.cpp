#include "io/integrator_stats_line.hpp"

namespace myofem::io {

std::string integrator_stats_line(const solve::IntegratorStats& s) {
  std::string line = "cvode: steps " + std::to_string(s.steps) + ", rhs evaluations " + std::to_string(s.rhs_evals) +
                     ", linear setups " + std::to_string(s.linear_setups) + ", factorizations " +
                     std::to_string(s.factorizations) + ", jacobian evaluations " + std::to_string(s.jacobian_evals) +
                     ", newton iterations " + std::to_string(s.newton_iters) + ", convergence failures " +
                     std::to_string(s.newton_conv_fails) + ", error test failures " +
                     std::to_string(s.error_test_fails);
  if (s.stability_order_reductions > 0)
    line += ", stability order reductions " + std::to_string(s.stability_order_reductions);
  return line;
}

void write_integrator_stats(const solve::IntegratorStats& stats, std::ostream& out) {
  out << integrator_stats_line(stats) << "\n";
}

}  // namespace myofem::io
