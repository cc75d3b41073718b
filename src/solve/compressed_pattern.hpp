#pragma once
/// @file compressed_pattern.hpp
/// The supervariables of a symmetric sparsity pattern, columns whose patterns
/// (with the diagonal) are identical, such as the DOFs of one node, and the
/// graph with one vertex for each: an ordering of that graph, expanded, is an
/// ordering of the matrix that keeps each supervariable together. Found by
/// hashing the patterns, whatever the DOF numbering.

#include <Eigen/SparseCore>

#include <vector>

namespace myofem::solve {

struct CompressedPattern {
  /// The members (columns) of supervariable s are
  /// members[member_start[s] .. member_start[s + 1]), ascending;
  /// supervariables are numbered in the order of their first members.
  std::vector<int> member_start, members;
  /// The compressed graph's lower triangle with its diagonal, compressed
  /// columns with sorted rows.
  std::vector<int> lower_outer, lower_inner;

  int size() const { return static_cast<int>(member_start.size()) - 1; }
};

/// The supervariables of the pattern of a's lower triangle (a square and
/// compressed; the upper triangle is not read), taken as symmetric.
CompressedPattern compress_pattern(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& a);

/// The permutation of a's columns (new position k holds column result[k])
/// that takes the supervariables in the order of compressed_order (an
/// ordering of the compressed graph in the same convention), each one's
/// members in ascending order.
std::vector<int> expand_ordering(const CompressedPattern& pattern, const std::vector<int>& compressed_order);

}  // namespace myofem::solve
