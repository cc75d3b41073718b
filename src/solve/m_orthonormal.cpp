#include "solve/m_orthonormal.hpp"

#include <cmath>
#include <stdexcept>

namespace myofem::solve {

std::vector<int> m_orthonormal_append(const SparseMatrix& mass, const Eigen::MatrixXd& columns, double drop_tolerance,
                                      MOrthonormalSet& set) {
  const Eigen::Index n = mass.rows();
  if (columns.cols() == 0) return {};
  if (columns.rows() != n) throw std::invalid_argument("m_orthonormal_append: M and the columns differ in size");
  if (set.vectors.cols() == 0) {
    set.vectors.resize(n, 0);
    set.mass_vectors.resize(n, 0);
  }
  if (set.vectors.rows() != n || set.mass_vectors.cols() != set.vectors.cols())
    throw std::invalid_argument("m_orthonormal_append: the set and M differ in size");
  Eigen::Index count = set.vectors.cols();
  set.vectors.conservativeResize(n, count + columns.cols());
  set.mass_vectors.conservativeResize(n, count + columns.cols());
  std::vector<int> kept;
  for (Eigen::Index j = 0; j < columns.cols(); ++j) {
    Eigen::VectorXd v = columns.col(j);
    if (!v.allFinite()) continue;
    // classical Gram-Schmidt twice ("twice is enough"), as matrix-vector
    // products: one pass over the basis each instead of a dot and an update
    // per vector; |v|_M^2 before it, by Pythagoras: the squared coefficients
    // and what remains (no product with M for it)
    double before = 0.0;
    Eigen::VectorXd coefficients;
    for (int pass = 0; pass < 2 && count > 0; ++pass) {
      coefficients.noalias() = set.mass_vectors.leftCols(count).transpose() * v;
      v.noalias() -= set.vectors.leftCols(count) * coefficients;
      before += coefficients.squaredNorm();
    }
    // M v afresh: updating it along would carry the cancellation's roundoff
    const Eigen::VectorXd mv = mass * v;
    const double remainder = std::max(0.0, v.dot(mv));
    const double norm0 = std::sqrt(before + remainder), norm = std::sqrt(remainder);
    if (!(norm0 > 0.0) || !std::isfinite(norm0)) continue;
    if (!(norm > drop_tolerance * norm0)) continue;
    set.vectors.col(count) = v / norm;
    set.mass_vectors.col(count) = mv / norm;
    kept.push_back(static_cast<int>(j));
    ++count;
  }
  set.vectors.conservativeResize(n, count);
  set.mass_vectors.conservativeResize(n, count);
  return kept;
}

}  // namespace myofem::solve
