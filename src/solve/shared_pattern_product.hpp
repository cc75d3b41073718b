#pragma once
/// @file shared_pattern_product.hpp
/// y += alpha A x + beta B z for two sparse matrices stored with one pattern
/// (the mass pattern that stiffness, damping and tangents share): one pass
/// over the indices instead of two matrix-vector products.

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace myofem::solve {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Whether a and b are compressed with identical outer and inner indices.
bool same_pattern(const SparseMatrix& a, const SparseMatrix& b);

/// y += alpha a x + beta b z; a and b must have the same pattern
/// (same_pattern), x, z and y a.cols(), a.cols() and a.rows() entries, y
/// aliasing neither x nor z.
inline void add_shared_pattern_product(const SparseMatrix& a, const Eigen::Ref<const Eigen::VectorXd>& x, double alpha,
                                       const SparseMatrix& b, const Eigen::Ref<const Eigen::VectorXd>& z, double beta,
                                       Eigen::Ref<Eigen::VectorXd> y) {
  const int* outer = a.outerIndexPtr();
  const int* rows = a.innerIndexPtr();
  const double* a_values = a.valuePtr();
  const double* b_values = b.valuePtr();
  for (Eigen::Index col = 0; col < a.outerSize(); ++col) {
    const double xc = alpha * x[col], zc = beta * z[col];
    for (int k = outer[col]; k < outer[col + 1]; ++k) y[rows[k]] += a_values[k] * xc + b_values[k] * zc;
  }
}

}  // namespace myofem::solve
