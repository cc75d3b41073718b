#include "solve/klu_linear_solver.hpp"

#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>

#include "solve/custom_linear_solver.hpp"

namespace myofem::solve {

KluLinearSolver::KluLinearSolver(const SecondOrderSystem& system) : m_system(system), m_matrix(system.mass()) {}

void KluLinearSolver::attach(void* cvode_memory, N_Vector like, SUNContext context, CVLsLinSysFn linear_system) {
  const long length = m_matrix.size();
  m_sparse_matrix = make_sparse_matrix(length, length, m_matrix.num_nonzeros(), context);
  std::copy(m_matrix.column_starts().begin(), m_matrix.column_starts().end(), SM_INDEXPTRS_S(m_sparse_matrix.get()));
  std::copy(m_matrix.row_indices().begin(), m_matrix.row_indices().end(), SM_INDEXVALS_S(m_sparse_matrix.get()));
  std::fill_n(SM_DATA_S(m_sparse_matrix.get()), m_matrix.num_nonzeros(), 0.0);
  m_klu = make_klu_linear_solver(like, m_sparse_matrix.get(), context);
  m_rhs = make_serial_vector(length, context);
  CustomLinearSolverOps ops;
  ops.type = SUNLINEARSOLVER_DIRECT;
  ops.initialize = &initialize_op;
  ops.setup = &setup_op;
  ops.solve = &solve_op;
  ops.lastflag = &lastflag_op;
  m_solver = make_custom_linear_solver(context, this, ops);
  check_sundials(CVodeSetLinearSolver(cvode_memory, m_solver.get(), m_sparse_matrix.get()), "CVodeSetLinearSolver",
                 SundialsFlagTable::cvode_linear_solver);
  check_sundials(CVodeSetLinSysFn(cvode_memory, linear_system), "CVodeSetLinSysFn",
                 SundialsFlagTable::cvode_linear_solver);
}

void KluLinearSolver::detach() noexcept {
  m_solver.reset();
  m_klu.reset();
  m_rhs.reset();
  m_sparse_matrix.reset();
}

int KluLinearSolver::setup_linear_system(double t, N_Vector y, booleantype jacobian_ok, booleantype* jacobian_current,
                                         double gamma, SUNMatrix matrix) {
  *jacobian_current = SUNFALSE;
  if (!jacobian_ok || !m_matrix.has_tangents()) {
    m_matrix.evaluate_tangents(m_system, t, serial_view(y));
    ++m_tangent_evaluations;
    *jacobian_current = SUNTRUE;
  }
  m_matrix.write_values(gamma, SM_DATA_S(matrix));
  ++m_setups;
  return 0;
}

int KluLinearSolver::initialize_op(SUNLinearSolver solver) { return SUNLinSolInitialize(from(solver).m_klu.get()); }

int KluLinearSolver::setup_op(SUNLinearSolver solver, SUNMatrix matrix) {
  KluLinearSolver& self = from(solver);
  self.m_last_flag = SUNLinSolSetup(self.m_klu.get(), matrix);
  return self.m_last_flag;
}

int KluLinearSolver::solve_op(SUNLinearSolver solver, SUNMatrix matrix, N_Vector x, N_Vector b, realtype tolerance) {
  KluLinearSolver& self = from(solver);
  // CVODE scales the solution for a changed gamma itself (a direct solver)
  self.m_matrix.scale_rhs(serial_view(b), serial_view(self.m_rhs.get()));
  self.m_last_flag = SUNLinSolSolve(self.m_klu.get(), matrix, x, self.m_rhs.get(), tolerance);
  return self.m_last_flag;
}

sunindextype KluLinearSolver::lastflag_op(SUNLinearSolver solver) { return from(solver).m_last_flag; }

}  // namespace myofem::solve
