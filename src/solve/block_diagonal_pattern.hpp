#pragma once
/// @file block_diagonal_pattern.hpp
/// The sparsity pattern of a matrix put together from square diagonal blocks,
/// each with a pattern of its own (several bodies' tangents, a rigid body's
/// one coordinate), plus coupling entries between blocks (contact, joints),
/// and where each block's entries lie in it, so that a block's values are
/// copied in by index, never by searching for coefficients. Couplings may
/// be added later (contact that reaches new pairs): the pattern then grows,
/// never shrinks, and its revision counts the changes.

#include <Eigen/SparseCore>

#include <utility>
#include <vector>

namespace myofem::solve {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class BlockDiagonalPattern {
 public:
  /// @param[in] blocks the diagonal blocks in order, square and compressed;
  ///   only their patterns are read (and copied)
  explicit BlockDiagonalPattern(const std::vector<const SparseMatrix*>& blocks);

  int size() const { return m_offsets.back(); }
  int num_blocks() const { return static_cast<int>(m_offsets.size()) - 1; }
  /// The first row (and column) of block b.
  int offset(int b) const { return m_offsets[b]; }

  /// Adds the entries (row, col) and (col, row) of the whole matrix.
  /// @return whether the pattern grew (then revision() counts one more)
  bool add_couplings(const std::vector<std::pair<int, int>>& entries);
  /// Whether every one of the entries, either way round, is in the pattern
  /// (one outside the matrix is not).
  bool holds(const std::vector<std::pair<int, int>>& entries) const;

  /// The pattern, compressed, all values zero.
  const SparseMatrix& pattern() const { return m_pattern; }
  /// How many times the pattern has grown since construction.
  int revision() const { return m_revision; }

  /// target's entries of block b := scale * block's values, by index.
  /// @param[in] block with the pattern block b was given
  /// @param[in,out] target with pattern() (other entries untouched)
  void assign_block(int b, const SparseMatrix& block, double scale, SparseMatrix& target) const;

 private:
  void rebuild();

  std::vector<int> m_offsets;  // num_blocks + 1
  std::vector<std::vector<int>> m_block_outer, m_block_inner;
  std::vector<std::pair<int, int>> m_couplings;  // sorted, unique, both orientations
  SparseMatrix m_pattern;
  std::vector<std::vector<int>> m_block_positions;  // per block: the pattern's value index of each block entry
  int m_revision = 0;
};

}  // namespace myofem::solve
