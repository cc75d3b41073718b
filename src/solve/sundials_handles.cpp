#include "solve/sundials_handles.hpp"

#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstdlib>
#include <memory>

#include "util/errors.hpp"

namespace myofem::solve {

namespace {

// CVODE's *GetReturnFlagName functions malloc their answer: own it here
std::string take_c_string(char* name) {
  const std::unique_ptr<char, decltype(&std::free)> owner(name, &std::free);
  return name != nullptr ? std::string(name) : std::string("unknown flag");
}

template <typename Pointer>
Pointer require_created(Pointer pointer, const char* function) {
  if (pointer == nullptr) throw SolverError(std::string(function) + " failed: returned NULL (out of memory?)");
  return pointer;
}

}  // namespace

std::string cvode_flag_name(long flag) { return take_c_string(CVodeGetReturnFlagName(flag)); }

std::string cvode_linear_solver_flag_name(long flag) { return take_c_string(CVodeGetLinReturnFlagName(flag)); }

void check_sundials(int retval, const char* function, SundialsFlagTable table) {
  if (retval >= 0) return;
  std::string message = std::string(function) + " failed: ";
  switch (table) {
    case SundialsFlagTable::cvode:
      message += cvode_flag_name(retval) + " (" + std::to_string(retval) + ")";
      break;
    case SundialsFlagTable::cvode_linear_solver:
      message += cvode_linear_solver_flag_name(retval) + " (" + std::to_string(retval) + ")";
      break;
    case SundialsFlagTable::none:
      message += "return code " + std::to_string(retval);
      break;
  }
  throw SolverError(message);
}

SunContext make_context() {
  SUNContext context = nullptr;
  check_sundials(SUNContext_Create(nullptr, &context), "SUNContext_Create", SundialsFlagTable::none);
  return SunContext(require_created(context, "SUNContext_Create"));
}

SunVector make_serial_vector(long length, SUNContext context) {
  return SunVector(require_created(N_VNew_Serial(length, context), "N_VNew_Serial"));
}

CvodeMemory make_cvode_memory(int multistep_method, SUNContext context) {
  return CvodeMemory(require_created(CVodeCreate(multistep_method, context), "CVodeCreate"));
}

SunMatrix make_dense_matrix(long rows, long columns, SUNContext context) {
  return SunMatrix(require_created(SUNDenseMatrix(rows, columns, context), "SUNDenseMatrix"));
}

SunLinearSolver make_dense_linear_solver(N_Vector like, SUNMatrix matrix, SUNContext context) {
  return SunLinearSolver(require_created(SUNLinSol_Dense(like, matrix, context), "SUNLinSol_Dense"));
}

SunMatrix make_sparse_matrix(long rows, long columns, long num_nonzeros, SUNContext context) {
  return SunMatrix(require_created(SUNSparseMatrix(rows, columns, num_nonzeros, CSC_MAT, context), "SUNSparseMatrix"));
}

SunLinearSolver make_klu_linear_solver(N_Vector like, SUNMatrix matrix, SUNContext context) {
  return SunLinearSolver(require_created(SUNLinSol_KLU(like, matrix, context), "SUNLinSol_KLU"));
}

SunNonlinearSolver make_fixed_point_solver(N_Vector like, int acceleration_vectors, SUNContext context) {
  return SunNonlinearSolver(
      require_created(SUNNonlinSol_FixedPoint(like, acceleration_vectors, context), "SUNNonlinSol_FixedPoint"));
}

SunMatrix make_empty_matrix(SUNContext context) {
  return SunMatrix(require_created(SUNMatNewEmpty(context), "SUNMatNewEmpty"));
}

SunLinearSolver make_empty_linear_solver(SUNContext context) {
  return SunLinearSolver(require_created(SUNLinSolNewEmpty(context), "SUNLinSolNewEmpty"));
}

Eigen::Map<Eigen::VectorXd> serial_view(N_Vector vector) {
  return {N_VGetArrayPointer_Serial(vector), static_cast<Eigen::Index>(N_VGetLength_Serial(vector))};
}

}  // namespace myofem::solve
