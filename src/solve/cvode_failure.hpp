#pragma once
/// @file cvode_failure.hpp
/// What goes wrong inside CVODE's C callbacks, kept until CVode returns and
/// then reported as one SolverError: no exception crosses a C callback.
///
/// Internal to myofem::solve.

#include <exception>
#include <string>

#include "util/errors.hpp"

namespace myofem::solve {

/// A time in seconds as the integrator's messages print it (6 significant digits).
std::string format_time(double time);

/// A failing CVode return flag, named and in words:
/// "CV_CONV_FAILURE (the nonlinear solver failed to converge ...)".
std::string describe_cvode_failure(int flag);

/// The exceptions the callbacks caught and CVODE's last messages.
class CallbackErrors {
 public:
  /// Runs body; a SolverError becomes `recoverable`, anything else `fatal`
  /// (the exception is kept for throw_failure).
  template <typename Body>
  int guarded(Body&& body, int recoverable, int fatal) noexcept {
    try {
      return body();
    } catch (const SolverError&) {
      m_recoverable = std::current_exception();
      return recoverable;
    } catch (...) {
      m_fatal = std::current_exception();
      return fatal;
    }
  }

  /// Forgets everything: a new advance begins.
  void clear();
  /// Forgets the last recoverable failure (CVODE recovered from it).
  void clear_recoverable() { m_recoverable = nullptr; }

  /// CVODE's error handler (CVodeSetErrHandlerFn); `errors` is the CallbackErrors.
  static void record_message(int error_code, const char* module, const char* function, char* message,
                             void* errors) noexcept;

  /// Throws SolverError "integration failed at t = <reached_time> s: <cause>"
  /// with the last recoverable failure and CVODE's message; an exception other
  /// than SolverError from a callback is nested in it.
  [[noreturn]] void throw_failure(double reached_time, const std::string& cause) const;

 private:
  std::exception_ptr m_recoverable;  // last SolverError from a callback
  std::exception_ptr m_fatal;        // any other exception from a callback
  std::string m_message;             // CVODE's last error message
  std::string m_warning;             // CVODE's last warning
};

}  // namespace myofem::solve
