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
  // M times all new columns at once (one pass over M), for their norms
  const Eigen::MatrixXd mass_columns = mass * columns;
  Eigen::Index count = set.vectors.cols();
  set.vectors.conservativeResize(n, count + columns.cols());
  set.mass_vectors.conservativeResize(n, count + columns.cols());
  std::vector<int> kept;
  for (Eigen::Index j = 0; j < columns.cols(); ++j) {
    Eigen::VectorXd v = columns.col(j);
    const double norm0 = std::sqrt(std::max(0.0, v.dot(mass_columns.col(j))));
    if (!(norm0 > 0.0) || !std::isfinite(norm0)) continue;
    for (int pass = 0; pass < 2; ++pass)
      for (Eigen::Index k = 0; k < count; ++k) v -= set.mass_vectors.col(k).dot(v) * set.vectors.col(k);
    // M v afresh: updating it along would carry the cancellation's roundoff
    const Eigen::VectorXd mv = mass * v;
    const double norm = std::sqrt(std::max(0.0, v.dot(mv)));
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
