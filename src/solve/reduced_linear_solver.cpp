#include "solve/reduced_linear_solver.hpp"

#include "solve/custom_linear_solver.hpp"

namespace myofem::solve {

ReducedLinearSolver::ReducedLinearSolver(const SecondOrderSystem& system, const SparseCholesky& mass_cholesky,
                                         const IntegratorOptions& options, CallbackErrors& errors)
    : m_newton(system, system.mass(), mass_cholesky, options), m_errors(errors) {}

void ReducedLinearSolver::attach_embedded(void* cvode_memory, SUNContext context) {
  m_cvode = cvode_memory;
  CustomLinearSolverOps ops;
  ops.type = SUNLINEARSOLVER_MATRIX_EMBEDDED;
  ops.initialize = &initialize_embedded_op;
  ops.setup = &setup_embedded_op;
  ops.solve = &solve_embedded_op;
  ops.lastflag = &lastflag_op;
  m_solver = make_custom_linear_solver(context, this, ops);
  check_sundials(CVodeSetLinearSolver(cvode_memory, m_solver.get(), nullptr), "CVodeSetLinearSolver",
                 SundialsFlagTable::cvode_linear_solver);
}

void ReducedLinearSolver::attach_direct(void* cvode_memory, SUNContext context, CVLsLinSysFn linear_system) {
  m_cvode = cvode_memory;
  m_placeholder = make_placeholder_matrix(context);
  CustomLinearSolverOps ops;
  ops.type = SUNLINEARSOLVER_DIRECT;
  ops.setup = &setup_direct_op;
  ops.solve = &solve_direct_op;
  ops.lastflag = &lastflag_op;
  m_solver = make_custom_linear_solver(context, this, ops);
  check_sundials(CVodeSetLinearSolver(cvode_memory, m_solver.get(), m_placeholder.get()), "CVodeSetLinearSolver",
                 SundialsFlagTable::cvode_linear_solver);
  check_sundials(CVodeSetLinSysFn(cvode_memory, linear_system), "CVodeSetLinSysFn",
                 SundialsFlagTable::cvode_linear_solver);
}

void ReducedLinearSolver::detach() noexcept {
  m_solver.reset();
  m_placeholder.reset();
  m_cvode = nullptr;
}

int ReducedLinearSolver::setup_linear_system(double t, N_Vector y, booleantype jacobian_ok,
                                             booleantype* jacobian_current, double gamma) {
  *jacobian_current = SUNFALSE;
  if (!jacobian_ok) {
    m_newton.evaluate_tangents(t, serial_view(y));
    *jacobian_current = SUNTRUE;
  }
  m_newton.factorize(gamma);
  return 0;
}

int ReducedLinearSolver::solve_embedded(N_Vector x, N_Vector b) {
  double gamma = 0.0;
  check_sundials(CVodeGetCurrentGamma(m_cvode, &gamma), "CVodeGetCurrentGamma");
  m_newton.update(m_cvode, gamma);
  const auto rhs = serial_view(b);
  auto solution = serial_view(x);
  m_newton.solve(rhs, gamma, solution);
  return SUNLS_SUCCESS;
}

int ReducedLinearSolver::initialize_embedded_op(SUNLinearSolver solver) {
  from(solver).m_newton.restart();
  return SUNLS_SUCCESS;
}

int ReducedLinearSolver::setup_embedded_op(SUNLinearSolver solver, SUNMatrix) {
  // CVODE 6.4 never calls this for a matrix-embedded solver; honour it anyway
  from(solver).m_newton.request_setup();
  return SUNLS_SUCCESS;
}

int ReducedLinearSolver::solve_embedded_op(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  ReducedLinearSolver& self = from(solver);
  self.m_last_flag = self.m_errors.guarded([&] { return self.solve_embedded(x, b); }, SUNLS_PACKAGE_FAIL_REC,
                                           SUNLS_PACKAGE_FAIL_UNREC);
  return self.m_last_flag;
}

// done in the linsys function
int ReducedLinearSolver::setup_direct_op(SUNLinearSolver, SUNMatrix) { return SUNLS_SUCCESS; }

int ReducedLinearSolver::solve_direct_op(SUNLinearSolver solver, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  ReducedLinearSolver& self = from(solver);
  self.m_last_flag = self.m_errors.guarded(
      [&] {
        const auto rhs = serial_view(b);
        auto solution = serial_view(x);
        // CVODE itself scales for a changed gamma here
        self.m_newton.solve(rhs, self.m_newton.factorized_gamma(), solution);
        return SUNLS_SUCCESS;
      },
      SUNLS_PACKAGE_FAIL_REC, SUNLS_PACKAGE_FAIL_UNREC);
  return self.m_last_flag;
}

sunindextype ReducedLinearSolver::lastflag_op(SUNLinearSolver solver) { return from(solver).m_last_flag; }

}  // namespace myofem::solve
