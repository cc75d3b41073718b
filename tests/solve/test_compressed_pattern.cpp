// compress_pattern and expand_ordering on node-block patterns (3 DOFs a node,
// some nodes partly held), a pattern without supervariables, and
// SparseCholesky, whose analysis tries the compressed graph's AMD ordering,
// solving such matrices against Eigen's LLT.

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <vector>

#include "grid_neighbours.hpp"
#include "solve/compressed_pattern.hpp"
#include "solve/sparse_cholesky.hpp"

using namespace myofem;
using solve::SparseMatrix;

namespace {

// A symmetric positive definite matrix coupling the DOFs of every node with
// those of its 26 neighbours on an n^3 grid, 3 DOFs a node except where
// held(node, component), the DOFs numbered in a shuffled order (not node by
// node), both triangles stored.
template <class Held>
SparseMatrix node_block_matrix(int n, Held held, std::vector<std::vector<int>>* dofs_of_node = nullptr) {
  const int nodes = n * n * n;
  std::vector<std::vector<int>> dofs(static_cast<std::size_t>(nodes));
  int count = 0;
  for (int node = 0; node < nodes; ++node)
    for (int c = 0; c < 3; ++c)
      if (!held(node, c)) dofs[static_cast<std::size_t>(node)].push_back(count++);
  std::vector<int> shuffle(static_cast<std::size_t>(count));
  std::iota(shuffle.begin(), shuffle.end(), 0);
  for (int k = 0; k < count; ++k) std::swap(shuffle[static_cast<std::size_t>(k)], shuffle[static_cast<std::size_t>((7 * k + 3) % count)]);
  for (auto& list : dofs)
    for (int& d : list) d = shuffle[static_cast<std::size_t>(d)];
  std::vector<Eigen::Triplet<double, int>> entries;
  std::vector<double> diagonal(static_cast<std::size_t>(count), 1.0);
  myofem::testing::for_each_grid_neighbour(n, [&](int p, int q) {
    for (int i : dofs[static_cast<std::size_t>(p)])
      for (int j : dofs[static_cast<std::size_t>(q)]) {
        if (p == q && i >= j) continue;
        const double value = -0.1 - 0.05 * std::sin(0.3 * (i + 3 * j));
        entries.emplace_back(i, j, value);
        entries.emplace_back(j, i, value);
        diagonal[static_cast<std::size_t>(i)] -= value;
        diagonal[static_cast<std::size_t>(j)] -= value;
      }
  });
  for (int i = 0; i < count; ++i) entries.emplace_back(i, i, diagonal[static_cast<std::size_t>(i)]);
  SparseMatrix m(count, count);
  m.setFromTriplets(entries.begin(), entries.end());
  m.makeCompressed();
  if (dofs_of_node) *dofs_of_node = dofs;
  return m;
}

// the supervariables as sets of columns
std::set<std::vector<int>> supervariables(const solve::CompressedPattern& pattern) {
  std::set<std::vector<int>> result;
  for (int s = 0; s < pattern.size(); ++s)
    result.emplace(pattern.members.begin() + pattern.member_start[static_cast<std::size_t>(s)],
                   pattern.members.begin() + pattern.member_start[static_cast<std::size_t>(s) + 1]);
  return result;
}

bool is_permutation_of(const std::vector<int>& order, int size) {
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> identity(static_cast<std::size_t>(size));
  std::iota(identity.begin(), identity.end(), 0);
  return sorted == identity;
}

}  // namespace

TEST(CompressedPattern, FindsTheNodesOfMixedSizesWhateverTheNumbering) {
  // node 0 held in x and y (1 DOF left), node 5 in z (2 left), a 3^3 grid:
  // on a grid of 27-point couplings every node is a supervariable of its own
  // (no two nodes have the same neighbours)
  auto held = [](int node, int c) { return (node == 0 && c < 2) || (node == 5 && c == 2); };
  std::vector<std::vector<int>> dofs;
  const SparseMatrix a = node_block_matrix(3, held, &dofs);
  const solve::CompressedPattern pattern = solve::compress_pattern(a);
  std::set<std::vector<int>> expected;
  for (auto node : dofs) {
    std::sort(node.begin(), node.end());
    expected.insert(node);
  }
  EXPECT_EQ(supervariables(pattern), expected);
  EXPECT_EQ(pattern.size(), 27);
  // numbered by first member, the compressed graph has the grid's couplings:
  // the corner node (0) has 7 neighbours, 8 entries with its diagonal
  for (int s = 0; s + 1 < pattern.size(); ++s)
    EXPECT_LT(pattern.members[static_cast<std::size_t>(pattern.member_start[static_cast<std::size_t>(s)])],
              pattern.members[static_cast<std::size_t>(pattern.member_start[static_cast<std::size_t>(s) + 1])]);
  int corner = -1;
  for (int s = 0; s < pattern.size(); ++s)
    if (pattern.member_start[static_cast<std::size_t>(s) + 1] - pattern.member_start[static_cast<std::size_t>(s)] == 1) corner = s;
  ASSERT_GE(corner, 0);
  int corner_entries = 0;  // its column and its row in the lower triangle
  for (int s = 0; s < pattern.size(); ++s)
    for (int k = pattern.lower_outer[static_cast<std::size_t>(s)]; k < pattern.lower_outer[static_cast<std::size_t>(s) + 1]; ++k)
      if (s == corner || pattern.lower_inner[static_cast<std::size_t>(k)] == corner) ++corner_entries;
  EXPECT_EQ(corner_entries, 8);
  // an ordering of the compressed graph expands to a permutation of the DOFs
  // with each node's DOFs together
  std::vector<int> reversed(static_cast<std::size_t>(pattern.size()));
  std::iota(reversed.rbegin(), reversed.rend(), 0);
  const std::vector<int> order = solve::expand_ordering(pattern, reversed);
  EXPECT_TRUE(is_permutation_of(order, static_cast<int>(a.rows())));
  const int last = reversed.front();
  EXPECT_TRUE(std::equal(order.begin(), order.begin() + (pattern.member_start[static_cast<std::size_t>(last) + 1] -
                                                        pattern.member_start[static_cast<std::size_t>(last)]),
                         pattern.members.begin() + pattern.member_start[static_cast<std::size_t>(last)]));
}

TEST(CompressedPattern, LeavesAPatternWithoutSupervariablesAsItIs) {
  // one DOF a node: no two columns alike
  const SparseMatrix a = node_block_matrix(4, [](int, int c) { return c > 0; });
  const solve::CompressedPattern pattern = solve::compress_pattern(a);
  EXPECT_EQ(pattern.size(), a.rows());
  EXPECT_EQ(static_cast<Eigen::Index>(pattern.lower_inner.size()), (a.nonZeros() + a.rows()) / 2);
}

TEST(CompressedPattern, SparseCholeskySolvesNodeBlockMatrices) {
  // small (the compressed graph's AMD is a candidate) and from 2000 rows
  for (int n : {4, 9}) {
    const SparseMatrix a = node_block_matrix(n, [](int node, int c) { return node % 5 == 0 && c == 1; });
    Eigen::VectorXd b(a.rows());
    for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = std::cos(0.7 * static_cast<double>(i));
    solve::SparseCholesky cholesky;
    cholesky.factorize(a);
    const Eigen::SimplicialLLT<SparseMatrix> reference(a);
    ASSERT_EQ(reference.info(), Eigen::Success);
    const Eigen::VectorXd expected = reference.solve(b);
    EXPECT_LT((cholesky.solve(b) - expected).lpNorm<Eigen::Infinity>() / expected.lpNorm<Eigen::Infinity>(), 1e-12)
        << a.rows() << " rows";
  }
}
