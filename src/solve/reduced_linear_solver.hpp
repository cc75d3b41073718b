#pragma once
/// @file reduced_linear_solver.hpp
/// The ReducedNewtonSolver as CVODE's linear solver, in one of two forms:
/// - embedded (reduced_embedded): a matrix-embedded solver that refreshes its
///   factorisation by CVODE's heuristics itself (CVODE 6.4 never calls the
///   setup of a matrix-embedded solver) and scales for a changed gamma;
/// - direct (reduced, dense_reduced): a "direct" solver over a placeholder
///   matrix, so that CVODE decides when to set up (its linsys function calls
///   setup_linear_system) and keeps its Newton heuristics.
///
/// Internal to myofem::solve (includes SUNDIALS headers).

#include <cvode/cvode_ls.h>

#include "solve/cvode_failure.hpp"
#include "solve/reduced_newton_solver.hpp"
#include "solve/sundials_handles.hpp"

namespace myofem::solve {

class ReducedLinearSolver {
 public:
  /// @param errors where the solve operations leave what they caught; outlives this
  ReducedLinearSolver(const SecondOrderSystem& system, const SparseCholesky& mass_cholesky,
                      const IntegratorOptions& options, CallbackErrors& errors);
  ReducedLinearSolver(const ReducedLinearSolver&) = delete;
  ReducedLinearSolver& operator=(const ReducedLinearSolver&) = delete;

  /// Hands the embedded form to CVODE (CVodeSetLinearSolver, no matrix).
  void attach_embedded(void* cvode_memory, SUNContext context);
  /// Hands the direct form to CVODE with `linear_system` as its linsys
  /// function, which must call setup_linear_system.
  void attach_direct(void* cvode_memory, SUNContext context, CVLsLinSysFn linear_system);
  /// Frees the SUNDIALS objects (after the CVODE memory that uses them).
  void detach() noexcept;

  /// Direct form: A = I - gamma J is "formed" (factorised) when CVODE asks;
  /// tangents are evaluated when CVODE says the Jacobian is not ok.
  int setup_linear_system(double t, N_Vector y, booleantype jacobian_ok, booleantype* jacobian_current, double gamma);

  ReducedNewtonSolver& newton() { return m_newton; }
  const ReducedNewtonSolver& newton() const { return m_newton; }

 private:
  int solve_embedded(N_Vector x, N_Vector b);

  static ReducedLinearSolver& from(SUNLinearSolver solver) {
    return *static_cast<ReducedLinearSolver*>(solver->content);
  }
  static int initialize_embedded_op(SUNLinearSolver solver);
  static int setup_embedded_op(SUNLinearSolver solver, SUNMatrix);
  static int solve_embedded_op(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, realtype);
  static int setup_direct_op(SUNLinearSolver, SUNMatrix);
  static int solve_direct_op(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, realtype);
  static sunindextype lastflag_op(SUNLinearSolver solver);

  ReducedNewtonSolver m_newton;
  CallbackErrors& m_errors;
  void* m_cvode = nullptr;  // the CVODE memory attached to, not owned
  int m_last_flag = SUNLS_SUCCESS;
  SunMatrix m_placeholder;  // direct form: no data, only its identity
  SunLinearSolver m_solver;
};

}  // namespace myofem::solve
