// A singular matrix is refused by every factorisation, whatever the scale of
// its rows: CHOLMOD (simplicial below, supernodal from a few thousand rows)
// and Eigen's sparse LU both "succeed" on a graph Laplacian (the null vector:
// all ones) through round-off. A regular matrix with rows scaled over 14
// decades is not refused by the Cholesky factorisation, and solves to
// round-off.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "grid_neighbours.hpp"
#include "solve/singular_pivot.hpp"
#include "solve/sparse_cholesky.hpp"
#include "util/errors.hpp"

using namespace myofem;
using solve::SparseMatrix;

namespace {

/// The weighted Laplacian of an n^3 grid with 26-neighbour coupling plus
/// `shift` on the diagonal (0: singular), with rows and columns scaled by
/// 10^(-decades/2 .. decades/2): S (L + shift I) S.
double row_scale(int row, int size, double decades);

SparseMatrix scaled_laplacian(int n, double shift, double decades) {
  const int size = n * n * n;
  std::vector<Eigen::Triplet<double, int>> entries;
  std::vector<double> diagonal(static_cast<std::size_t>(size), shift);
  myofem::testing::for_each_grid_neighbour(n, [&](int i, int j) {
    if (i >= j) return;
    const double value = 1.0 + 0.5 * std::sin(0.3 * (i + 3 * j));
    entries.emplace_back(i, j, -value);
    entries.emplace_back(j, i, -value);
    diagonal[static_cast<std::size_t>(i)] += value;
    diagonal[static_cast<std::size_t>(j)] += value;
  });
  for (int i = 0; i < size; ++i) entries.emplace_back(i, i, diagonal[static_cast<std::size_t>(i)]);
  SparseMatrix a(size, size);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::VectorXd scale(size);
  for (int i = 0; i < size; ++i) scale[i] = row_scale(i, size, decades);
  a = scale.asDiagonal() * a * scale.asDiagonal();
  a.makeCompressed();
  return a;
}

/// 10^(-decades/2 .. decades/2) over the rows.
double row_scale(int row, int size, double decades) {
  return std::pow(10.0, decades * (static_cast<double>(row) / (size - 1) - 0.5));
}

class SingularPivot : public ::testing::TestWithParam<int> {};

}  // namespace

// 4^3 = 64 rows (simplicial) and 13^3 = 2197 (supernodal, two orderings tried)
INSTANTIATE_TEST_SUITE_P(Grids, SingularPivot, ::testing::Values(4, 13));

TEST_P(SingularPivot, CholeskyRefusesASingularMatrix) {
  solve::SparseCholesky cholesky;
  try {
    cholesky.factorize(scaled_laplacian(GetParam(), 0.0, 14.0));
    FAIL() << "a singular matrix was factorised";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
  }
}

TEST_P(SingularPivot, CholeskyTakesARegularMatrixOfAnyRowScale) {
  // rows over 14 decades: each pivot against its own diagonal entry does not see the scale
  const SparseMatrix a = scaled_laplacian(GetParam(), 1e-3, 14.0);
  solve::SparseCholesky cholesky;
  cholesky.factorize(a);
  // S x = (L + shift I)^-1 S^-1 b: compare in the unscaled unknowns
  const int size = static_cast<int>(a.rows());
  Eigen::VectorXd scaled(size), x(size);
  for (int i = 0; i < size; ++i) scaled[i] = 1.0 + static_cast<double>(i) / size, x[i] = scaled[i] / row_scale(i, size, 14.0);
  const Eigen::VectorXd solved = cholesky.solve(a * x);
  double error = 0.0;
  for (int i = 0; i < size; ++i) error = std::max(error, std::abs(solved[i] * row_scale(i, size, 14.0) - scaled[i]));
  EXPECT_LT(error, 1e-8);
}

TEST_P(SingularPivot, SparseLUSeesTheSameSingularity) {
  // partial pivoting picks rows by size: a column's largest entry is its
  // scale only while the rows are of one size (a mesh's DOFs in one unit)
  const SparseMatrix singular = scaled_laplacian(GetParam(), 0.0, 0.0);
  solve::SparseLUSolver lu;
  lu.compute(singular);
  // Eigen reports success (only an exact zero pivot stops it), with a pivot of round-off
  if (lu.info() == Eigen::Success) {
    EXPECT_LE(solve::smallest_relative_pivot(lu, singular), solve::singular_pivot_ratio);
  }
  EXPECT_FALSE(solve::is_regular(lu, singular));

  const SparseMatrix regular = scaled_laplacian(GetParam(), 1e-3, 0.0);
  lu.compute(regular);
  EXPECT_GT(solve::smallest_relative_pivot(lu, regular), 1e-6);
  EXPECT_TRUE(solve::is_regular(lu, regular));
}
