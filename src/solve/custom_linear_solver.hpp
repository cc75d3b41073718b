#pragma once
/// @file custom_linear_solver.hpp
/// The one place that fills SUNDIALS operation tables by hand: a linear
/// solver of myofem's own (SUNLinSolNewEmpty with the caller's operations)
/// and the data-less matrix a "direct" solver of our own is handed.
///
/// Internal to myofem::solve (includes SUNDIALS headers).

#include "solve/sundials_handles.hpp"

namespace myofem::solve {

/// The operations a custom linear solver brings; the builder adds the rest
/// (gettype from `type`, getid = SUNLINEARSOLVER_CUSTOM, and a `free` that
/// leaves `content` alone: the solver does not own it).
struct CustomLinearSolverOps {
  /// SUNLINEARSOLVER_DIRECT (CVODE decides when to set up, through a linsys
  /// function) or SUNLINEARSOLVER_MATRIX_EMBEDDED (no matrix)
  SUNLinearSolver_Type type = SUNLINEARSOLVER_DIRECT;
  int (*initialize)(SUNLinearSolver) = nullptr;  ///< may stay null
  int (*setup)(SUNLinearSolver, SUNMatrix) = nullptr;
  int (*solve)(SUNLinearSolver, SUNMatrix, N_Vector, N_Vector, realtype) = nullptr;
  sunindextype (*lastflag)(SUNLinearSolver) = nullptr;
};

/// A linear solver whose `content` is `content` (not owned) and whose
/// operations are `ops`'. Throws SolverError when SUNDIALS cannot allocate it.
SunLinearSolver make_custom_linear_solver(SUNContext context, void* content, const CustomLinearSolverOps& ops);

/// A matrix that carries no data, only its identity (SUNMATRIX_CUSTOM): what
/// CVODE needs to treat a custom solver as "direct".
SunMatrix make_placeholder_matrix(SUNContext context);

}  // namespace myofem::solve
