#include "solve/cvode_failure.hpp"

#include <cvode/cvode.h>

#include <sstream>

#include "solve/sundials_handles.hpp"

namespace myofem::solve {

namespace {

// what a failing CVode return flag means, in words
const char* describe_cvode_flag(int flag) {
  switch (flag) {
    case CV_TOO_MUCH_WORK: return "took too many internal steps before reaching the output time";
    case CV_TOO_MUCH_ACC: return "the requested accuracy cannot be reached (tolerances too tight)";
    case CV_ERR_FAILURE: return "the local error test failed repeatedly or with |h| = hmin";
    case CV_CONV_FAILURE: return "the nonlinear solver failed to converge repeatedly or with |h| = hmin";
    case CV_LINIT_FAIL: return "the linear solver failed to initialise";
    case CV_LSETUP_FAIL: return "the linear solver setup failed unrecoverably";
    case CV_LSOLVE_FAIL: return "the linear solve failed unrecoverably";
    case CV_RHSFUNC_FAIL: return "the force evaluation failed unrecoverably";
    case CV_FIRST_RHSFUNC_ERR: return "the force evaluation failed at the initial state";
    case CV_REPTD_RHSFUNC_ERR: return "the force evaluation failed recoverably too many times";
    case CV_UNREC_RHSFUNC_ERR: return "the force evaluation failed and the step could not be recovered";
    case CV_NLS_FAIL: return "the nonlinear solver failed unrecoverably";
    case CV_TOO_CLOSE: return "the output time is too close to the start time";
    case CV_BAD_T: return "the output time lies outside the last step";
    case CV_ILL_INPUT: return "an input to CVODE was illegal";
    default: return "CVODE failed";
  }
}

}  // namespace

std::string format_time(double time) {
  std::ostringstream out;
  out.precision(6);
  out << time;
  return out.str();
}

std::string describe_cvode_failure(int flag) { return cvode_flag_name(flag) + " (" + describe_cvode_flag(flag) + ")"; }

void CallbackErrors::clear() {
  m_recoverable = nullptr;
  m_fatal = nullptr;
  m_message.clear();
  m_warning.clear();
}

void CallbackErrors::record_message(int error_code, const char* module, const char* function, char* message,
                                    void* errors) noexcept {
  try {
    CallbackErrors& self = *static_cast<CallbackErrors*>(errors);
    const std::string text = std::string(module) + " (" + function + "): " + message;
    if (error_code == CV_WARNING)
      self.m_warning = text;
    else
      self.m_message = text;
  } catch (...) {
    // the message is lost; the return flag still reports the failure
  }
}

void CallbackErrors::throw_failure(double reached_time, const std::string& cause) const {
  std::string message = "integration failed at t = " + format_time(reached_time) + " s: " + cause;
  if (m_fatal) {
    try {
      std::rethrow_exception(m_fatal);
    } catch (const std::exception& error) {
      std::throw_with_nested(SolverError(message + "; the system threw: " + error.what()));
    } catch (...) {
      std::throw_with_nested(SolverError(message + "; the system threw a non-standard exception"));
    }
  }
  if (m_recoverable) {
    try {
      std::rethrow_exception(m_recoverable);
    } catch (const std::exception& error) {
      message += std::string("; last recoverable failure: ") + error.what();
    }
  }
  if (!m_message.empty()) message += "; " + m_message;
  if (!m_warning.empty()) message += "; warning: " + m_warning;
  throw SolverError(message);
}

}  // namespace myofem::solve
