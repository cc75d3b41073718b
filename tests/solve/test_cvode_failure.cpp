// The callbacks' error capture alone: what guarded() returns for each kind
// of exception and what throw_failure() then reports.

#include <gtest/gtest.h>

#include <cvode/cvode.h>

#include <stdexcept>
#include <string>

#include "solve/cvode_failure.hpp"
#include "util/errors.hpp"

namespace myofem::solve {
namespace {

std::string failure_message(const CallbackErrors& errors, double time, const std::string& cause) {
  try {
    errors.throw_failure(time, cause);
  } catch (const SolverError& error) {
    return error.what();
  }
  return "";
}

TEST(CallbackErrors, PassesTheBodysResultThrough) {
  CallbackErrors errors;
  EXPECT_EQ(errors.guarded([] { return 7; }, 1, -1), 7);
  EXPECT_EQ(failure_message(errors, 0.5, "cause"), "integration failed at t = 0.5 s: cause");
}

TEST(CallbackErrors, ASolverErrorIsRecoverableAndReported) {
  CallbackErrors errors;
  EXPECT_EQ(errors.guarded([]() -> int { throw SolverError("element 3 inverted"); }, 1, -1), 1);
  EXPECT_EQ(failure_message(errors, 0.0123, "CV_CONV_FAILURE"),
            "integration failed at t = 0.0123 s: CV_CONV_FAILURE; last recoverable failure: element 3 inverted");
  errors.clear_recoverable();
  EXPECT_EQ(failure_message(errors, 0.0123, "x"), "integration failed at t = 0.0123 s: x");
}

TEST(CallbackErrors, AnyOtherExceptionIsFatalAndNested) {
  CallbackErrors errors;
  EXPECT_EQ(errors.guarded([]() -> int { throw std::logic_error("pattern changed"); }, 1, -1), -1);
  try {
    errors.throw_failure(2.0, "CV_RHSFUNC_FAIL");
    FAIL() << "throw_failure returned";
  } catch (const SolverError& error) {
    EXPECT_EQ(std::string(error.what()),
              "integration failed at t = 2 s: CV_RHSFUNC_FAIL; the system threw: pattern changed");
    try {
      std::rethrow_if_nested(error);
      FAIL() << "nothing nested";
    } catch (const std::logic_error& nested) {
      EXPECT_STREQ(nested.what(), "pattern changed");
    }
  }
}

TEST(CallbackErrors, KeepsCvodesLastMessageAndWarningUntilCleared) {
  CallbackErrors errors;
  char warning[] = "t + h = t";
  char message[] = "at t = 1, mxstep steps taken";
  CallbackErrors::record_message(CV_WARNING, "CVODE", "CVode", warning, &errors);
  CallbackErrors::record_message(CV_TOO_MUCH_WORK, "CVODE", "CVode", message, &errors);
  EXPECT_EQ(failure_message(errors, 1.0, "c"),
            "integration failed at t = 1 s: c; CVODE (CVode): at t = 1, mxstep steps taken; "
            "warning: CVODE (CVode): t + h = t");
  errors.clear();
  EXPECT_EQ(failure_message(errors, 1.0, "c"), "integration failed at t = 1 s: c");
}

TEST(CvodeFailure, NamesAndDescribesTheFlag) {
  EXPECT_EQ(describe_cvode_failure(CV_CONV_FAILURE),
            "CV_CONV_FAILURE (the nonlinear solver failed to converge repeatedly or with |h| = hmin)");
  EXPECT_EQ(format_time(0.000123456789), "0.000123457");
}

}  // namespace
}  // namespace myofem::solve
