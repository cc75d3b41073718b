// SparseCholesky against Eigen's own simplicial Cholesky: refactorisations
// with new values in the analysed pattern, a new pattern of the same size and
// nonzero count, and a matrix that is not positive definite, on both of
// CHOLMOD's factorisations (simplicial for the small grid, supernodal for the
// large ones) where they differ, and on both of its analyses (its default
// below 2000 rows, a choice of two orderings above).

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include "grid_neighbours.hpp"
#include "solve/sparse_cholesky.hpp"
#include "util/errors.hpp"

using namespace myofem;
using solve::SparseMatrix;

namespace {

// A symmetric, diagonally dominant matrix on an n^3 grid: every node coupled
// to its 26 neighbours (dropped where skip(i, j) says so) and i to j for each
// (i, j) of extra, with values that vary with seed, both triangles stored.
template <class Skip>
SparseMatrix grid_matrix(int n, double seed, Skip skip, const std::vector<std::pair<int, int>>& extra = {}) {
  std::vector<Eigen::Triplet<double, int>> entries;
  const int size = n * n * n;
  std::vector<double> diagonal(static_cast<std::size_t>(size), 1.0);
  for (const auto& [i, j] : extra) {
    entries.emplace_back(i, j, -1.0);
    entries.emplace_back(j, i, -1.0);
    diagonal[i] += 1.0;
    diagonal[j] += 1.0;
  }
  myofem::testing::for_each_grid_neighbour(n, [&](int i, int j) {
    if (i == j || skip(i, j)) return;
    const double value = -1.0 - 0.5 * std::sin(seed * (i + 3 * j));
    entries.emplace_back(i, j, value);
    entries.emplace_back(j, i, value);
    diagonal[i] += -value;
    diagonal[j] += -value;
  });
  for (int i = 0; i < size; ++i) entries.emplace_back(i, i, diagonal[i] * (1.0 + 0.1 * std::cos(seed * i)));
  SparseMatrix a(size, size);
  a.setFromTriplets(entries.begin(), entries.end());
  a.makeCompressed();
  return a;
}

SparseMatrix grid_matrix(int n, double seed) {
  return grid_matrix(n, seed, [](int, int) { return false; });
}

Eigen::VectorXd right_hand_side(Eigen::Index size) {
  Eigen::VectorXd b(size);
  for (Eigen::Index i = 0; i < size; ++i) b[i] = std::cos(0.7 * i) + 0.1 * i;
  return b;
}

// |x - A^-1 b|_inf / |A^-1 b|_inf with Eigen's simplicial LL^T as reference
double relative_error(const SparseMatrix& a, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const Eigen::SimplicialLLT<SparseMatrix> reference(a);
  EXPECT_EQ(reference.info(), Eigen::Success);
  const Eigen::VectorXd expected = reference.solve(b);
  return (x - expected).lpNorm<Eigen::Infinity>() / expected.lpNorm<Eigen::Infinity>();
}

class SparseCholeskyTest : public ::testing::TestWithParam<int> {};

}  // namespace

// grid sides: 4 (64 rows, simplicial), 12 (1728 rows, supernodal) and 13
// (2197 rows: supernodal, with the orderings tried from 2000 rows)
INSTANTIATE_TEST_SUITE_P(Grids, SparseCholeskyTest, ::testing::Values(4, 12, 13));

TEST_P(SparseCholeskyTest, TakesTheFactorisationItsSizeCalls) {
  solve::SparseCholesky cholesky;
  cholesky.factorize(grid_matrix(GetParam(), 0.3));
  EXPECT_EQ(cholesky.supernodal(), GetParam() >= 12);
}

TEST_P(SparseCholeskyTest, RefactorisesNewValuesInTheSamePattern) {
  solve::SparseCholesky cholesky;
  const Eigen::VectorXd b = right_hand_side(GetParam() * GetParam() * GetParam());
  for (double seed : {0.3, 1.7, 2.9}) {
    const SparseMatrix a = grid_matrix(GetParam(), seed);
    cholesky.factorize(a);
    EXPECT_LT(relative_error(a, b, cholesky.solve(b)), 1e-12) << "seed " << seed;
    Eigen::VectorXd x;
    cholesky.solve_in_place(b, x);
    EXPECT_LT(relative_error(a, b, x), 1e-12) << "seed " << seed;
  }
  EXPECT_EQ(cholesky.num_factorizations(), 3);
}

TEST_P(SparseCholeskyTest, ReanalysesANewPatternOfTheSameNonzeroCount) {
  const int n = GetParam();
  // one neighbour coupling traded for one between opposite corners, which
  // the first matrix's factor does not hold: same size and count
  const int last = n * n * n - 1;
  const SparseMatrix first = grid_matrix(n, 0.3, [](int, int) { return false; });
  const SparseMatrix second = grid_matrix(n, 0.3, [](int i, int j) { return i == 0 && j == 1; }, {{0, last}});
  ASSERT_EQ(first.nonZeros(), second.nonZeros());
  solve::SparseCholesky cholesky;
  const Eigen::VectorXd b = right_hand_side(first.rows());
  cholesky.factorize(first);
  EXPECT_LT(relative_error(first, b, cholesky.solve(b)), 1e-12);
  cholesky.factorize(second);
  EXPECT_LT(relative_error(second, b, cholesky.solve(b)), 1e-12);
}

// supernodal only: the simplicial factorisation is LDL^T, which takes an
// indefinite matrix without complaint
TEST(SparseCholesky, RefusesAnIndefiniteMatrixAndRecovers) {
  const SparseMatrix a = grid_matrix(12, 0.3);
  SparseMatrix indefinite = a;
  indefinite.coeffRef(a.rows() / 2, a.rows() / 2) = -1.0;
  solve::SparseCholesky cholesky;
  cholesky.factorize(a);
  EXPECT_THROW(cholesky.factorize(indefinite), SolverError);
  cholesky.factorize(a);
  const Eigen::VectorXd b = right_hand_side(a.rows());
  EXPECT_LT(relative_error(a, b, cholesky.solve(b)), 1e-12);
}

TEST_P(SparseCholeskyTest, FactorisesWithATakenAnalysis) {
  const SparseMatrix a = grid_matrix(GetParam(), 0.3), b_matrix = grid_matrix(GetParam(), 1.7);
  const Eigen::VectorXd b = right_hand_side(a.rows());
  solve::SparseCholesky analysed;
  analysed.factorize(a);
  solve::SparseCholesky taker;
  taker.take_analysis(analysed);
  EXPECT_EQ(taker.supernodal(), analysed.supernodal());
  taker.factorize(b_matrix);
  EXPECT_LT(relative_error(b_matrix, b, taker.solve(b)), 1e-12);
  // the same factorisation as an analysis of its own: the same solution, bit for bit
  solve::SparseCholesky own;
  own.factorize(b_matrix);
  const Eigen::VectorXd x = taker.solve(b), x_own = own.solve(b);
  EXPECT_EQ(std::memcmp(x.data(), x_own.data(), sizeof(double) * static_cast<std::size_t>(x.size())), 0);
  // the two factors are independent
  EXPECT_LT(relative_error(a, b, analysed.solve(b)), 1e-12);
  analysed.factorize(grid_matrix(GetParam(), 2.9));
  EXPECT_LT(relative_error(b_matrix, b, taker.solve(b)), 1e-12);
}

TEST_P(SparseCholeskyTest, FactorisesASumAsTheSumItself) {
  const SparseMatrix a = grid_matrix(GetParam(), 0.3), b = grid_matrix(GetParam(), 1.7), c = grid_matrix(GetParam(), 2.9);
  const double gamma = 0.37;
  SparseMatrix sum = a;
  for (Eigen::Index k = 0; k < sum.nonZeros(); ++k)
    sum.valuePtr()[k] = a.valuePtr()[k] + gamma * b.valuePtr()[k] + gamma * gamma * c.valuePtr()[k];
  const Eigen::VectorXd rhs = right_hand_side(a.rows());
  solve::SparseCholesky summed, assembled;
  summed.factorize_sum({{1.0, a}, {gamma, b}, {gamma * gamma, c}});
  assembled.factorize(sum);
  const Eigen::VectorXd x = summed.solve(rhs), x_assembled = assembled.solve(rhs);
  EXPECT_EQ(std::memcmp(x.data(), x_assembled.data(), sizeof(double) * static_cast<std::size_t>(x.size())), 0);
  EXPECT_LT(relative_error(sum, rhs, x), 1e-12);
  EXPECT_EQ(summed.num_factorizations(), 1);
}

TEST_P(SparseCholeskyTest, FactorisesTheSymmetricPartOfASum) {
  // the triangles scaled apart, the symmetric part kept: a matrix whose lower
  // triangle alone would give 3/4 of its off-diagonal entries
  SparseMatrix a = grid_matrix(GetParam(), 0.3), b = grid_matrix(GetParam(), 1.7);
  for (SparseMatrix* m : {&a, &b})
    for (int col = 0; col < m->outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(*m, col); it; ++it)
        if (it.row() != col) it.valueRef() *= it.row() < col ? 1.25 : 0.75;
  const double gamma = 0.5;
  const SparseMatrix sum = a + gamma * b;
  const SparseMatrix symmetric_part = 0.5 * (sum + SparseMatrix(sum.transpose()));
  const Eigen::VectorXd rhs = right_hand_side(a.rows());
  solve::SparseCholesky cholesky;
  cholesky.factorize_sum({{1.0, a}, {gamma, b}}, true);
  EXPECT_LT(relative_error(symmetric_part, rhs, cholesky.solve(rhs)), 1e-12);
  // and again in the same pattern, the symmetric part's positions kept
  cholesky.factorize_sum({{gamma, a}, {1.0, b}}, true);
  const SparseMatrix other = gamma * a + b;
  EXPECT_LT(relative_error(0.5 * (other + SparseMatrix(other.transpose())), rhs, cholesky.solve(rhs)), 1e-12);
}

TEST(SparseCholesky, RefusesTheSymmetricPartOfAPatternThatIsNotSymmetric) {
  // one entry below the diagonal without its transpose
  const SparseMatrix grid = grid_matrix(4, 0.3);
  std::vector<Eigen::Triplet<double, int>> entries;
  for (int col = 0; col < grid.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(grid, col); it; ++it) entries.emplace_back(it.row(), col, it.value());
  entries.emplace_back(static_cast<int>(grid.rows()) - 1, 0, -0.01);
  SparseMatrix a(grid.rows(), grid.cols());
  a.setFromTriplets(entries.begin(), entries.end());
  a.makeCompressed();
  solve::SparseCholesky cholesky;
  EXPECT_THROW(cholesky.factorize_sum({{1.0, a}}, true), std::invalid_argument);
  EXPECT_THROW(cholesky.factorize_sum({{1.0, a}, {1.0, grid}}), std::invalid_argument);  // patterns differ
}

TEST_P(SparseCholeskyTest, KeepsATakenAnalysisWhenTheSourceAnalysesAnotherPattern) {
  const int n = GetParam();
  const SparseMatrix a = grid_matrix(n, 0.3), a_later = grid_matrix(n, 1.7);
  const SparseMatrix other = grid_matrix(n, 0.3, [](int i, int j) { return i == 0 && j == 1; }, {{0, n * n * n - 1}});
  const Eigen::VectorXd b = right_hand_side(a.rows());
  solve::SparseCholesky taker;
  {
    solve::SparseCholesky source;
    source.factorize(a);
    taker.take_analysis(source);
    source.factorize(other);  // a new analysis for the source
    EXPECT_LT(relative_error(other, b, source.solve(b)), 1e-12);
  }  // and the source gone
  taker.factorize(a_later);
  EXPECT_LT(relative_error(a_later, b, taker.solve(b)), 1e-12);
  EXPECT_EQ(taker.num_factorizations(), 1);
}

TEST_P(SparseCholeskyTest, HalfSolvesComposeToTheSolveAndTurnTheMatrixIntoTheIdentity) {
  const SparseMatrix a = grid_matrix(GetParam(), 0.3);
  solve::SparseCholesky cholesky;
  cholesky.factorize(a);
  const Eigen::VectorXd b = right_hand_side(a.rows());
  Eigen::VectorXd half, x;
  if (!cholesky.is_ll()) {
    // simplicial LDL^T (the small grid): no halves to take
    EXPECT_FALSE(cholesky.supernodal());
    EXPECT_THROW(cholesky.solve_half_in_place(false, b, half), std::logic_error);
    return;
  }
  // a = P^T L L^T P: (P^T L^-T)(L^-1 P) b = a^-1 b
  cholesky.solve_half_in_place(false, b, half);
  cholesky.solve_half_in_place(true, half, x);
  EXPECT_LT(relative_error(a, b, x), 1e-12);
  // L^-1 P a P^T L^-T y = y
  cholesky.solve_half_in_place(true, b, half);
  const Eigen::VectorXd product = a * half;
  cholesky.solve_half_in_place(false, product, x);
  EXPECT_LT((x - b).lpNorm<Eigen::Infinity>(), 1e-12 * b.lpNorm<Eigen::Infinity>());
}
