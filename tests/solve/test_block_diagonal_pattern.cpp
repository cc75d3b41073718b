// The pattern of diagonal blocks plus couplings: a block's values copied in
// by index land where a dense assembly puts them; couplings grow the pattern
// (symmetric, never shrinking) and keep every block entry in place.

#include <gtest/gtest.h>

#include <random>

#include "solve/block_diagonal_pattern.hpp"

using namespace myofem;

namespace {

solve::SparseMatrix random_block(int n, double density, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) {
    entries.emplace_back(i, i, 1.0 + unit(random));
    for (int j = 0; j < i; ++j)
      if (unit(random) < density) {
        const double v = unit(random) - 0.5;
        entries.emplace_back(i, j, v);
        entries.emplace_back(j, i, v);
      }
  }
  solve::SparseMatrix m(n, n);
  m.setFromTriplets(entries.begin(), entries.end());
  m.makeCompressed();
  return m;
}

}  // namespace

TEST(BlockDiagonalPattern, BlocksCopiedByIndexLandWhereADenseAssemblyPutsThem) {
  const solve::SparseMatrix a = random_block(7, 0.3, 1), b = random_block(1, 0.0, 2), c = random_block(12, 0.2, 3);
  solve::BlockDiagonalPattern layout({&a, &b, &c});
  EXPECT_EQ(layout.size(), 20);
  EXPECT_EQ(layout.offset(2), 8);
  EXPECT_EQ(layout.pattern().nonZeros(), a.nonZeros() + b.nonZeros() + c.nonZeros());
  EXPECT_EQ(layout.revision(), 0);

  // couplings between the blocks: block a's row 3 with c's 5, b's only entry with a's 0 and c's 11
  const std::vector<std::pair<int, int>> couplings = {{3, 8 + 5}, {7, 0}, {7, 19}};
  EXPECT_FALSE(layout.holds(couplings));
  EXPECT_TRUE(layout.add_couplings(couplings));
  EXPECT_TRUE(layout.holds(couplings));
  EXPECT_EQ(layout.revision(), 1);
  EXPECT_EQ(layout.pattern().nonZeros(), a.nonZeros() + b.nonZeros() + c.nonZeros() + 6);
  EXPECT_FALSE(layout.add_couplings({{8 + 5, 3}}));  // already there, either way round
  EXPECT_EQ(layout.revision(), 1);

  solve::SparseMatrix target = layout.pattern();
  layout.assign_block(0, a, 1.0, target);
  layout.assign_block(1, b, 2.0, target);
  layout.assign_block(2, c, -1.0, target);
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(20, 20);
  expected.block(0, 0, 7, 7) = Eigen::MatrixXd(a);
  expected.block(7, 7, 1, 1) = 2.0 * Eigen::MatrixXd(b);
  expected.block(8, 8, 12, 12) = -Eigen::MatrixXd(c);
  EXPECT_EQ((Eigen::MatrixXd(target) - expected).cwiseAbs().maxCoeff(), 0.0);

  // growing again keeps the blocks' positions right
  EXPECT_TRUE(layout.add_couplings({{1, 15}, {6, 9}}));
  target = layout.pattern();
  layout.assign_block(2, c, 1.0, target);
  layout.assign_block(0, a, 1.0, target);
  expected.setZero();
  expected.block(0, 0, 7, 7) = Eigen::MatrixXd(a);
  expected.block(8, 8, 12, 12) = Eigen::MatrixXd(c);
  EXPECT_EQ((Eigen::MatrixXd(target) - expected).cwiseAbs().maxCoeff(), 0.0);

  EXPECT_THROW(layout.assign_block(0, c, 1.0, target), std::logic_error);
  EXPECT_THROW(layout.add_couplings({{0, 20}}), std::out_of_range);
  EXPECT_THROW(layout.add_couplings({{-1, 3}}), std::out_of_range);
  // an entry outside the matrix is not held (and reads nothing outside it:
  // tools/run_tests.sh --sanitize found holds() reading past the columns)
  EXPECT_FALSE(layout.holds({{0, 20}}));
  EXPECT_FALSE(layout.holds({{20, 0}}));
}
