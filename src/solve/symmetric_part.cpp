#include "solve/symmetric_part.hpp"

#include <stdexcept>
#include <vector>

namespace myofem::solve {

namespace {

/// For each stored entry (i, j) the position of (j, i), if the pattern is
/// symmetric: walking the columns in order, column i meets the rows j of its
/// mirrored entries in ascending order, so one cursor per column finds them.
bool mirror_positions(const SparseMatrix& a, std::vector<int>& mirror) {
  const Eigen::Index n = a.outerSize();
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  std::vector<int> cursor(outer, outer + n);
  mirror.resize(static_cast<std::size_t>(a.nonZeros()));
  for (Eigen::Index j = 0; j < n; ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int i = inner[k];
      int& at = cursor[static_cast<std::size_t>(i)];
      if (at >= outer[i + 1] || inner[at] != j) return false;
      mirror[static_cast<std::size_t>(k)] = at++;
    }
  return true;
}

}  // namespace

void symmetrize(SparseMatrix& matrix) {
  if (matrix.rows() != matrix.cols()) throw std::invalid_argument("symmetrize: the matrix is not square");
  std::vector<int> mirror;
  if (matrix.isCompressed() && mirror_positions(matrix, mirror)) {
    double* values = matrix.valuePtr();
    for (std::size_t k = 0; k < mirror.size(); ++k) {
      const std::size_t m = static_cast<std::size_t>(mirror[k]);
      if (m <= k) continue;  // each pair once (the diagonal is its own mirror)
      const double mean = 0.5 * (values[k] + values[m]);
      values[k] = values[m] = mean;
    }
    return;
  }
  const SparseMatrix transpose = matrix.transpose();
  matrix = 0.5 * (matrix + transpose);
}

}  // namespace myofem::solve
