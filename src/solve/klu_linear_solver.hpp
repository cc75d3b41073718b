#pragma once
/// @file klu_linear_solver.hpp
/// SUNLinSol_KLU on the row-scaled 2n x 2n Newton system
/// diag(I, M) (I - gamma J) (FirstOrderNewtonMatrix), wrapped in a "direct"
/// solver of our own that scales the right-hand side the same way
/// (b_v -> M b_v). CVODE decides when to set up: its linsys function calls
/// setup_linear_system, which fills the matrix that KLU then factorises.
///
/// Internal to myofem::solve (includes SUNDIALS headers).

#include "solve/first_order_newton_matrix.hpp"
#include "solve/second_order_system.hpp"
#include "solve/sundials_handles.hpp"

#include <cvode/cvode_ls.h>

namespace myofem::solve {

class KluLinearSolver {
 public:
  /// @param system outlives this; its mass() gives the pattern
  explicit KluLinearSolver(const SecondOrderSystem& system);
  KluLinearSolver(const KluLinearSolver&) = delete;
  KluLinearSolver& operator=(const KluLinearSolver&) = delete;

  /// Hands the solver to CVODE with `linear_system` as its linsys function,
  /// which must call setup_linear_system.
  /// @param like a vector of the state's length (2n)
  void attach(void* cvode_memory, N_Vector like, SUNContext context, CVLsLinSysFn linear_system);
  /// Frees the SUNDIALS objects (after the CVODE memory that uses them).
  void detach() noexcept;

  /// Fills diag(I, M) (I - gamma J) into `matrix`, with new tangents when
  /// CVODE says the Jacobian is not ok (or none were evaluated yet).
  int setup_linear_system(double t, N_Vector y, booleantype jacobian_ok, booleantype* jacobian_current, double gamma,
                          SUNMatrix matrix);

  /// matrix fills + KLU factorisations since reset_counters(), across restarts
  long num_setups() const { return m_setups; }
  /// tangents() calls since reset_counters()
  long num_tangent_evaluations() const { return m_tangent_evaluations; }
  void reset_counters() { m_setups = m_tangent_evaluations = 0; }

 private:
  static KluLinearSolver& from(SUNLinearSolver solver) { return *static_cast<KluLinearSolver*>(solver->content); }
  static int initialize_op(SUNLinearSolver solver);
  static int setup_op(SUNLinearSolver solver, SUNMatrix matrix);
  static int solve_op(SUNLinearSolver solver, SUNMatrix matrix, N_Vector x, N_Vector b, realtype tolerance);
  static sunindextype lastflag_op(SUNLinearSolver solver);

  const SecondOrderSystem& m_system;
  FirstOrderNewtonMatrix m_matrix;
  long m_setups = 0;
  long m_tangent_evaluations = 0;
  int m_last_flag = SUNLS_SUCCESS;
  SunMatrix m_sparse_matrix;  // the 2n x 2n CSC Newton matrix
  SunVector m_rhs;            // the scaled right-hand side
  SunLinearSolver m_klu;      // SUNLinSol_KLU, wrapped by m_solver
  SunLinearSolver m_solver;
};

}  // namespace myofem::solve
