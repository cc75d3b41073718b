#include "solve/custom_linear_solver.hpp"

namespace myofem::solve {

namespace {

SUNLinearSolver_Type direct_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_Type matrix_embedded_type(SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; }
SUNLinearSolver_ID custom_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

int free_not_owned(SUNLinearSolver solver) {
  if (solver == nullptr) return SUNLS_SUCCESS;
  solver->content = nullptr;  // the caller's, not the solver's
  SUNLinSolFreeEmpty(solver);
  return SUNLS_SUCCESS;
}

SUNMatrix_ID custom_matrix_id(SUNMatrix) { return SUNMATRIX_CUSTOM; }
void free_placeholder(SUNMatrix matrix) { SUNMatFreeEmpty(matrix); }

}  // namespace

SunLinearSolver make_custom_linear_solver(SUNContext context, void* content, const CustomLinearSolverOps& ops) {
  SunLinearSolver handle = make_empty_linear_solver(context);
  SUNLinearSolver solver = handle.get();
  solver->content = content;
  solver->ops->gettype = ops.type == SUNLINEARSOLVER_MATRIX_EMBEDDED ? &matrix_embedded_type : &direct_type;
  solver->ops->getid = &custom_id;
  solver->ops->initialize = ops.initialize;
  solver->ops->setup = ops.setup;
  solver->ops->solve = ops.solve;
  solver->ops->lastflag = ops.lastflag;
  solver->ops->free = &free_not_owned;
  return handle;
}

SunMatrix make_placeholder_matrix(SUNContext context) {
  SunMatrix matrix = make_empty_matrix(context);
  matrix.get()->ops->getid = &custom_matrix_id;
  matrix.get()->ops->destroy = &free_placeholder;
  return matrix;
}

}  // namespace myofem::solve
