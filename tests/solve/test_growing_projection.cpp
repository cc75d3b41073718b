// solve/growing_projection.hpp: Phi^T A Phi kept while the basis grows by
// columns, against the product computed directly (dense), for a symmetric
// and an unsymmetric sparse A, and a basis that changes its leading columns.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "solve/growing_projection.hpp"

using namespace myofem;
using solve::SparseMatrix;

namespace {

SparseMatrix random_sparse(int n, bool symmetric, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::uniform_int_distribution<int> index(0, n - 1);
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, 4.0);
  for (int k = 0; k < 4 * n; ++k) {
    const int i = index(random), j = index(random);
    const double v = value(random);
    entries.emplace_back(i, j, v);
    if (symmetric) entries.emplace_back(j, i, v);
  }
  SparseMatrix a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  return a;
}

void expect_projection_of(solve::GrowingProjection& projection, const SparseMatrix& a, const Eigen::MatrixXd& basis) {
  const Eigen::MatrixXd expected = basis.transpose() * Eigen::MatrixXd(a) * basis;
  const Eigen::MatrixXd& got = projection.project(basis);
  ASSERT_EQ(got.rows(), basis.cols());
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
}

}  // namespace

TEST(GrowingProjection, GrowsColumnByColumnAsTheDirectProduct) {
  for (const bool symmetric : {true, false}) {
    const int n = 60;
    const SparseMatrix a = random_sparse(n, symmetric, symmetric ? 3u : 5u);
    const Eigen::MatrixXd full = Eigen::MatrixXd::Random(n, 12);
    solve::GrowingProjection projection(a);
    expect_projection_of(projection, a, full.leftCols(5));
    EXPECT_EQ(projection.columns_multiplied(), 5);
    expect_projection_of(projection, a, full.leftCols(6));
    expect_projection_of(projection, a, full.leftCols(12));
    EXPECT_EQ(projection.columns_multiplied(), 12) << "each column multiplied once while the basis grows";
    expect_projection_of(projection, a, full.leftCols(12));  // the same basis again
    EXPECT_EQ(projection.columns_multiplied(), 12);
  }
}

TEST(GrowingProjection, ABasisWithOtherLeadingColumnsIsProjectedAfresh) {
  const int n = 40;
  const SparseMatrix a = random_sparse(n, false, 7u);
  solve::GrowingProjection projection(a);
  Eigen::MatrixXd basis = Eigen::MatrixXd::Random(n, 6);
  expect_projection_of(projection, a, basis);
  basis(3, 0) += 0.5;  // a leading column changed
  expect_projection_of(projection, a, basis);
  EXPECT_EQ(projection.columns_multiplied(), 12);
  expect_projection_of(projection, a, basis.leftCols(4));  // fewer columns
}
