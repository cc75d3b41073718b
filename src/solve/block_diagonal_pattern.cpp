#include "solve/block_diagonal_pattern.hpp"

#include <algorithm>
#include <stdexcept>

namespace myofem::solve {

BlockDiagonalPattern::BlockDiagonalPattern(const std::vector<const SparseMatrix*>& blocks) {
  m_offsets.push_back(0);
  for (const SparseMatrix* block : blocks) {
    if (block->rows() != block->cols() || !block->isCompressed())
      throw std::invalid_argument("BlockDiagonalPattern: a block is not square and compressed");
    m_offsets.push_back(m_offsets.back() + static_cast<int>(block->rows()));
    m_block_outer.emplace_back(block->outerIndexPtr(), block->outerIndexPtr() + block->outerSize() + 1);
    m_block_inner.emplace_back(block->innerIndexPtr(), block->innerIndexPtr() + block->nonZeros());
  }
  rebuild();
}

bool BlockDiagonalPattern::holds(const std::vector<std::pair<int, int>>& entries) const {
  const int* outer = m_pattern.outerIndexPtr();
  const int* inner = m_pattern.innerIndexPtr();
  auto has = [&](int row, int col) {
    if (row < 0 || col < 0 || row >= size() || col >= size()) return false;
    return std::binary_search(inner + outer[col], inner + outer[col + 1], row);
  };
  return std::all_of(entries.begin(), entries.end(),
                     [&](const std::pair<int, int>& e) { return has(e.first, e.second) && has(e.second, e.first); });
}

bool BlockDiagonalPattern::add_couplings(const std::vector<std::pair<int, int>>& entries) {
  // checked before holds(), which reads the pattern's columns at these indices
  for (const auto& [row, col] : entries)
    if (row < 0 || col < 0 || row >= size() || col >= size())
      throw std::out_of_range("BlockDiagonalPattern: a coupling entry lies outside the matrix");
  if (holds(entries)) return false;
  for (const auto& [row, col] : entries) {
    m_couplings.emplace_back(row, col);
    m_couplings.emplace_back(col, row);
  }
  std::sort(m_couplings.begin(), m_couplings.end());
  m_couplings.erase(std::unique(m_couplings.begin(), m_couplings.end()), m_couplings.end());
  rebuild();
  ++m_revision;
  return true;
}

void BlockDiagonalPattern::rebuild() {
  std::vector<Eigen::Triplet<double>> entries;
  for (int b = 0; b < num_blocks(); ++b) {
    const int first = m_offsets[b];
    for (int col = 0; col + 1 < static_cast<int>(m_block_outer[b].size()); ++col)
      for (int k = m_block_outer[b][col]; k < m_block_outer[b][col + 1]; ++k)
        entries.emplace_back(first + m_block_inner[b][k], first + col, 0.0);
  }
  for (const auto& [row, col] : m_couplings) entries.emplace_back(row, col, 0.0);
  m_pattern = SparseMatrix(size(), size());
  m_pattern.setFromTriplets(entries.begin(), entries.end());
  m_pattern.makeCompressed();

  // each block column's rows are a sorted subsequence of the pattern's column
  m_block_positions.assign(num_blocks(), {});
  const int* outer = m_pattern.outerIndexPtr();
  const int* inner = m_pattern.innerIndexPtr();
  for (int b = 0; b < num_blocks(); ++b) {
    const int first = m_offsets[b];
    std::vector<int>& positions = m_block_positions[b];
    positions.resize(m_block_inner[b].size());
    for (int col = 0; col + 1 < static_cast<int>(m_block_outer[b].size()); ++col) {
      int at = outer[first + col];
      for (int k = m_block_outer[b][col]; k < m_block_outer[b][col + 1]; ++k) {
        const int row = first + m_block_inner[b][k];
        while (inner[at] != row) ++at;
        positions[k] = at;
      }
    }
  }
}

void BlockDiagonalPattern::assign_block(int b, const SparseMatrix& block, double scale, SparseMatrix& target) const {
  const std::vector<int>& positions = m_block_positions[b];
  if (block.nonZeros() != static_cast<Eigen::Index>(positions.size()) || target.nonZeros() != m_pattern.nonZeros())
    throw std::logic_error("BlockDiagonalPattern::assign_block: a matrix does not have its pattern");
  const double* values = block.valuePtr();
  double* out = target.valuePtr();
  for (std::size_t k = 0; k < positions.size(); ++k) out[positions[k]] = scale * values[k];
}

}  // namespace myofem::solve
