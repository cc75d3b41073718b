// solve/nonnegative_least_squares: the KKT conditions at its solution, the
// exact minimiser of small problems by enumerating every active set, a
// known sparse nonnegative solution recovered, and the early stop at a
// relative residual; each with a full gradient every step (screen 0,
// Lawson and Hanson's own) and with the screen of a few columns between
// full passes.

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <random>

#include "solve/nonnegative_least_squares.hpp"
#include "random_matrix.hpp"

using myofem::solve::nonnegative_least_squares;

namespace {

using myofem::testing_support::random_matrix;

/// The minimiser by brute force: the least-squares solution on every
/// subset of columns, the best one that is nonnegative.
Eigen::VectorXd enumerated_minimiser(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const int n = static_cast<int>(a.cols());
  Eigen::VectorXd best = Eigen::VectorXd::Zero(n);
  double best_residual = b.norm();
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<int> set;
    for (int j = 0; j < n; ++j)
      if (mask & (1 << j)) set.push_back(j);
    Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(set.size()));
    for (std::size_t k = 0; k < set.size(); ++k) sub.col(static_cast<Eigen::Index>(k)) = a.col(set[k]);
    const Eigen::VectorXd z = sub.colPivHouseholderQr().solve(b);
    if (z.minCoeff() < 0.0) continue;
    const double residual = (sub * z - b).norm();
    if (residual < best_residual) {
      best_residual = residual;
      best.setZero();
      for (std::size_t k = 0; k < set.size(); ++k) best[set[k]] = z[static_cast<Eigen::Index>(k)];
    }
  }
  return best;
}

}  // namespace

TEST(NonnegativeLeastSquares, MeetsTheKktConditionsAndEqualsTheEnumeratedMinimiser) {
  for (unsigned seed = 1; seed <= 20; ++seed)
    for (int screen : {0, 1, 2, 3, -1}) {
      SCOPED_TRACE("screen " + std::to_string(screen));
      const Eigen::MatrixXd a = random_matrix(12, 7, seed);
      const Eigen::VectorXd b = random_matrix(12, 1, 100 + seed);
      const auto found = nonnegative_least_squares(a, b, 0.0, -1, screen);
      ASSERT_TRUE(found.converged) << seed;
      EXPECT_GE(found.x.minCoeff(), 0.0);
      // KKT: the gradient A^T (b - A x) is <= 0 where x = 0 and zero where x > 0
      const Eigen::VectorXd gradient = a.transpose() * (b - a * found.x);
      for (int j = 0; j < 7; ++j) {
        if (found.x[j] > 0.0) EXPECT_NEAR(gradient[j], 0.0, 1e-10) << seed << " " << j;
        else EXPECT_LE(gradient[j], 1e-10) << seed << " " << j;
      }
      const Eigen::VectorXd reference = enumerated_minimiser(a, b);
      EXPECT_LT((found.x - reference).cwiseAbs().maxCoeff(), 1e-10) << seed;
      EXPECT_NEAR(found.residual_norm, (a * found.x - b).norm(), 1e-12);
    }
}

TEST(NonnegativeLeastSquares, RecoversASparseNonnegativeSolution) {
  // more columns than rows: b = A x* with x* >= 0 on 5 of 60 columns
  const Eigen::MatrixXd a = random_matrix(40, 60, 7).cwiseAbs();
  Eigen::VectorXd truth = Eigen::VectorXd::Zero(60);
  truth[3] = 1.5;
  truth[17] = 0.25;
  truth[29] = 2.0;
  truth[44] = 0.75;
  truth[58] = 1.0;
  for (int screen : {0, 4, -1}) {
    const auto found = nonnegative_least_squares(a, a * truth, 0.0, -1, screen);
    EXPECT_TRUE(found.converged) << screen;
    EXPECT_LT((found.x - truth).cwiseAbs().maxCoeff(), 1e-9) << screen;
  }
}

TEST(NonnegativeLeastSquares, TheScreenFindsTheSameMinimiserInFewerFullGradients) {
  // a larger problem than can be enumerated, with many columns active at
  // the minimiser (unique: A has full column rank): the screened solve must
  // reach the full-gradient solve's minimiser and its KKT conditions, since
  // it ends only on a full pass that finds no column to join
  const Eigen::MatrixXd a = random_matrix(120, 80, 5);
  const Eigen::VectorXd b = random_matrix(120, 1, 6) + a * Eigen::VectorXd::Constant(80, 0.3);
  const auto full = nonnegative_least_squares(a, b, 0.0, -1, 0);
  ASSERT_TRUE(full.converged);
  const long active = (full.x.array() > 0.0).count();
  ASSERT_GT(active, 20);
  ASSERT_LT(active, 80);
  EXPECT_GE(full.gradient_passes, full.iterations);  // a full gradient before every join
  for (int screen : {1, 5, 20}) {
    const auto found = nonnegative_least_squares(a, b, 0.0, -1, screen);
    ASSERT_TRUE(found.converged) << screen;
    EXPECT_LT((found.x - full.x).cwiseAbs().maxCoeff(), 1e-9) << screen;
    EXPECT_NEAR(found.residual_norm, (a * found.x - b).norm(), 1e-10) << screen;
    if (screen > 1) {
      EXPECT_LT(found.gradient_passes, found.iterations / 2) << screen;
    }
    const Eigen::VectorXd gradient = a.transpose() * (b - a * found.x);
    for (int j = 0; j < 80; ++j)
      if (found.x[j] == 0.0) {
        EXPECT_LE(gradient[j], 1e-9) << screen << " " << j;
      }
  }
}

TEST(NonnegativeLeastSquares, StopsEarlyAtTheRelativeResidualWithFewColumns) {
  // b the sum of all columns (every weight 1 fits exactly): at a tolerance
  // it stops with a residual under it and far fewer nonzero weights
  const Eigen::MatrixXd a = random_matrix(30, 400, 11).cwiseAbs();
  const Eigen::VectorXd b = a * Eigen::VectorXd::Ones(400);
  long greedy = 0;  // the nonzero weights with a full gradient every step
  for (int screen : {0, 8, -1}) {
    SCOPED_TRACE("screen " + std::to_string(screen));
    const auto found = nonnegative_least_squares(a, b, 0.05, -1, screen);
    EXPECT_TRUE(found.converged);
    EXPECT_LE((a * found.x - b).norm(), 0.05 * b.norm());
    EXPECT_NEAR(found.residual_norm, (a * found.x - b).norm(), 1e-9 * b.norm());
    const long nonzero = (found.x.array() > 0.0).count();
    EXPECT_GT(nonzero, 0);
    EXPECT_LT(nonzero, 31);  // at most one column per row stays independent
    EXPECT_GE(found.x.minCoeff(), 0.0);
    if (screen == 0) {
      greedy = nonzero;
    } else {
      EXPECT_LE(nonzero, greedy + greedy / 4) << "the screen's picks cost sparsity";
    }
  }
}

TEST(NonnegativeLeastSquares, RefusesMismatchedSizes) {
  EXPECT_THROW(nonnegative_least_squares(Eigen::MatrixXd::Zero(3, 2), Eigen::VectorXd::Zero(4)),
               std::invalid_argument);
}
