// solve/symmetric_part: (A + A^T) / 2 in place, against the dense formula,
// for a symmetric pattern (kept) and a pattern that is not (rebuilt).

#include <gtest/gtest.h>

#include <vector>

#include "solve/symmetric_part.hpp"

using myofem::solve::SparseMatrix;

namespace {

SparseMatrix from_triplets(int n, const std::vector<Eigen::Triplet<double>>& entries) {
  SparseMatrix a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  a.makeCompressed();
  return a;
}

}  // namespace

TEST(Symmetrize, KeepsASymmetricPatternAndAveragesEachPairOfMirroredValues) {
  // a banded pattern (symmetric), unsymmetric values, one explicit zero
  std::vector<Eigen::Triplet<double>> entries;
  const int n = 7;
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - 2); i <= std::min(n - 1, j + 2); ++i)
      entries.emplace_back(i, j, i == 1 && j == 3 ? 0.0 : 1.0 + i + 10.0 * j + 0.01 * i * j * j);
  SparseMatrix a = from_triplets(n, entries);
  const Eigen::MatrixXd dense = Eigen::MatrixXd(a);
  const Eigen::Index stored = a.nonZeros();
  const std::vector<int> rows(a.innerIndexPtr(), a.innerIndexPtr() + stored);
  myofem::solve::symmetrize(a);
  EXPECT_EQ(a.nonZeros(), stored);
  EXPECT_EQ(std::vector<int>(a.innerIndexPtr(), a.innerIndexPtr() + stored), rows);
  EXPECT_EQ((Eigen::MatrixXd(a) - 0.5 * (dense + dense.transpose())).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Symmetrize, RebuildsAPatternThatIsNotSymmetric) {
  SparseMatrix a = from_triplets(4, {{0, 0, 2.0}, {2, 0, 4.0}, {1, 1, 3.0}, {3, 2, -6.0}, {0, 3, 1.0}});
  const Eigen::MatrixXd dense = Eigen::MatrixXd(a);
  myofem::solve::symmetrize(a);
  EXPECT_EQ((Eigen::MatrixXd(a) - 0.5 * (dense + dense.transpose())).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.coeff(0, 2), 2.0);
  EXPECT_EQ(a.coeff(2, 3), -3.0);
}
