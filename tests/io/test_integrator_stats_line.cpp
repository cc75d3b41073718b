// `--stats`: the one line every integrating command prints, in the words
// and order the scripts that read it expect (tools/work_precision.py and
// tests/app/test_stress read "cvode: steps N").

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>

#include "io/integrator_stats_line.hpp"

namespace {

myofem::solve::IntegratorStats counters() {
  myofem::solve::IntegratorStats s;
  s.steps = 6709;
  s.rhs_evals = 9873;
  s.linear_setups = 1201;
  s.factorizations = 1199;
  s.jacobian_evals = 96;
  s.newton_iters = 9871;
  s.newton_conv_fails = 3;
  s.error_test_fails = 412;
  return s;
}

TEST(IntegratorStatsLine, EveryCounterInItsPlace) {
  EXPECT_EQ(myofem::io::integrator_stats_line(counters()),
            "cvode: steps 6709, rhs evaluations 9873, linear setups 1201, factorizations 1199, jacobian evaluations 96, "
            "newton iterations 9871, convergence failures 3, error test failures 412");
}

TEST(IntegratorStatsLine, OrderReductionsOnlyWhenStabilityDetectionCutAnOrder) {
  myofem::solve::IntegratorStats s = counters();
  s.stability_order_reductions = 2;
  const std::string line = myofem::io::integrator_stats_line(s);
  EXPECT_EQ(line.substr(line.rfind(", ") + 2), "stability order reductions 2");
  EXPECT_EQ(myofem::io::integrator_stats_line(counters()).find("stability"), std::string::npos);
}

TEST(IntegratorStatsLine, OneLineAsTheScriptsReadIt) {
  std::ostringstream out;
  myofem::io::write_integrator_stats(counters(), out);
  const std::string text = out.str();
  ASSERT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\n'), text.size() - 1);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex("cvode: steps ([0-9]+)")));  // test_stress's pattern
  EXPECT_EQ(m[1], "6709");
}

}  // namespace
