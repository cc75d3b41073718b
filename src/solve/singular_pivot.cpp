#include "solve/singular_pivot.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "util/errors.hpp"
#include "util/number_format.hpp"

namespace myofem::solve {

double smallest_relative_pivot(const SparseLUSolver& lu, const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& a) {
  const Eigen::Index n = a.cols();
  // the scale of each column of a, at its place in the factorised order:
  // column i of a is column perm_c(i) of the permuted matrix
  std::vector<double> scale(static_cast<std::size_t>(n), 0.0);
  const auto& permutation = lu.colsPermutation().indices();
  for (Eigen::Index i = 0; i < n; ++i) {
    double largest = 0.0;
    for (Eigen::SparseMatrix<double, Eigen::ColMajor, int>::InnerIterator it(a, i); it; ++it)
      largest = std::max(largest, std::abs(it.value()));
    scale[static_cast<std::size_t>(permutation.size() ? permutation(i) : i)] = largest;
  }
  // U's diagonal sits in L's supernodes (as SparseLU::absDeterminant reads it)
  const auto& supernodes = lu.matrixL().m_mapL;
  double smallest = 1.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    double pivot = 0.0;
    for (typename std::decay_t<decltype(supernodes)>::InnerIterator it(supernodes, j); it; ++it)
      if (it.index() == j) {
        pivot = std::abs(it.value());
        break;
      }
    const double column = scale[static_cast<std::size_t>(j)];
    if (column > 0.0) smallest = std::min(smallest, pivot / column);
  }
  return smallest;
}

bool is_regular(const SparseLUSolver& lu, const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& a) {
  return lu.info() == Eigen::Success && smallest_relative_pivot(lu, a) > singular_pivot_ratio;
}

void require_regular_pivot(double ratio, long row) {
  if (ratio > singular_pivot_ratio) return;
  throw SolverError("sparse Cholesky factorisation failed: the matrix is singular (a pivot " + format_number(ratio) +
                    " of its diagonal entry, at row " + std::to_string(row) +
                    "; is the body held against every rigid motion?)");
}

}  // namespace myofem::solve
