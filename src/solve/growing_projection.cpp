#include "solve/growing_projection.hpp"

#include <stdexcept>

#include "util/profiler.hpp"

namespace myofem::solve {

GrowingProjection::GrowingProjection(const SparseMatrix& matrix) : m_matrix(&matrix) {
  const double norm = matrix.norm();
  m_symmetric = matrix.rows() == matrix.cols() && SparseMatrix(matrix - SparseMatrix(matrix.transpose())).norm() <= 1e-14 * norm;
}

const Eigen::MatrixXd& GrowingProjection::project(const Eigen::MatrixXd& basis) {
  MYOFEM_PROFILE_SCOPE("solve.reduced.projection");
  const SparseMatrix& a = *m_matrix;
  if (basis.rows() != a.rows()) throw std::invalid_argument("GrowingProjection: the basis has the wrong row count");
  const Eigen::Index r = basis.cols();
  Eigen::Index k = m_basis.cols();
  if (k > r || m_basis.rows() != basis.rows() || basis.leftCols(k) != m_basis) k = 0;
  if (k == r) return m_projection;
  Eigen::MatrixXd projection(r, r);
  if (a.nonZeros() == 0) {
    projection.setZero();
  } else {
    const auto added = basis.rightCols(r - k);
    const Eigen::MatrixXd a_added = a * added;  // n x (r - k)
    m_columns_multiplied += r - k;
    // (k = 0 after a basis that does not extend the last: nothing carries over)
    if (k > 0) projection.topLeftCorner(k, k) = m_projection;
    projection.rightCols(r - k).noalias() = basis.transpose() * a_added;  // Phi^T A N
    if (k > 0) {
      // N^T A Phi_old = (A^T N)^T Phi_old
      if (m_symmetric) {
        projection.bottomLeftCorner(r - k, k) = projection.topRightCorner(k, r - k).transpose();
      } else {
        const Eigen::MatrixXd at_added = a.transpose() * added;
        projection.bottomLeftCorner(r - k, k).noalias() = at_added.transpose() * m_basis;
      }
    }
  }
  m_basis = basis;
  m_projection = std::move(projection);
  return m_projection;
}

}  // namespace myofem::solve
