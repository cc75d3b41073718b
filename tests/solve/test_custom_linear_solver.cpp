// The one builder of SUNDIALS operation tables, through SUNDIALS' own
// generic calls (what CVODE calls).

#include <gtest/gtest.h>

#include "solve/custom_linear_solver.hpp"

namespace myofem::solve {
namespace {

struct Counters {
  int initialized = 0;
  int set_up = 0;
  int solved = 0;
};

Counters& counters(SUNLinearSolver solver) { return *static_cast<Counters*>(solver->content); }

CustomLinearSolverOps counting_ops(SUNLinearSolver_Type type) {
  CustomLinearSolverOps ops;
  ops.type = type;
  ops.initialize = [](SUNLinearSolver s) { return ++counters(s).initialized, SUNLS_SUCCESS; };
  ops.setup = [](SUNLinearSolver s, SUNMatrix) { return ++counters(s).set_up, SUNLS_SUCCESS; };
  ops.solve = [](SUNLinearSolver s, SUNMatrix, N_Vector, N_Vector, realtype) {
    return ++counters(s).solved, SUNLS_SUCCESS;
  };
  ops.lastflag = [](SUNLinearSolver s) -> sunindextype { return 100 + counters(s).solved; };
  return ops;
}

TEST(CustomLinearSolver, ReportsItsTypeAndRoutesTheCallsToItsContent) {
  const SunContext context = make_context();
  for (const SUNLinearSolver_Type type : {SUNLINEARSOLVER_DIRECT, SUNLINEARSOLVER_MATRIX_EMBEDDED}) {
    Counters seen;
    {
      const SunLinearSolver solver = make_custom_linear_solver(context.get(), &seen, counting_ops(type));
      EXPECT_EQ(SUNLinSolGetType(solver.get()), type);
      EXPECT_EQ(SUNLinSolGetID(solver.get()), SUNLINEARSOLVER_CUSTOM);
      EXPECT_EQ(SUNLinSolInitialize(solver.get()), SUNLS_SUCCESS);
      EXPECT_EQ(SUNLinSolSetup(solver.get(), nullptr), SUNLS_SUCCESS);
      EXPECT_EQ(SUNLinSolSolve(solver.get(), nullptr, nullptr, nullptr, 0.0), SUNLS_SUCCESS);
      EXPECT_EQ(SUNLinSolLastFlag(solver.get()), 101);
    }
    // freed without touching its content (a stack object here)
    EXPECT_EQ(seen.initialized, 1);
    EXPECT_EQ(seen.set_up, 1);
    EXPECT_EQ(seen.solved, 1);
  }
}

TEST(CustomLinearSolver, LeavesAnOmittedInitializeToSundials) {
  const SunContext context = make_context();
  Counters seen;
  CustomLinearSolverOps ops = counting_ops(SUNLINEARSOLVER_DIRECT);
  ops.initialize = nullptr;
  const SunLinearSolver solver = make_custom_linear_solver(context.get(), &seen, ops);
  EXPECT_EQ(solver.get()->ops->initialize, nullptr);
  EXPECT_EQ(SUNLinSolInitialize(solver.get()), SUNLS_SUCCESS);  // SUNDIALS: no op, success
  EXPECT_EQ(seen.initialized, 0);
}

TEST(PlaceholderMatrix, IsCustomAndCarriesNoData) {
  const SunContext context = make_context();
  const SunMatrix matrix = make_placeholder_matrix(context.get());
  EXPECT_EQ(SUNMatGetID(matrix.get()), SUNMATRIX_CUSTOM);
  EXPECT_EQ(matrix.get()->content, nullptr);
}

}  // namespace
}  // namespace myofem::solve
