#include "solve/reduced_basis.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "util/profiler.hpp"

namespace myofem::solve {

Modes excited_modes(const Modes& pool, const Eigen::MatrixXd& loads, int count, double relative_tolerance,
                    int* num_skipped) {
  if (num_skipped) *num_skipped = 0;
  if (pool.eigenvalues.size() == 0) return pool;  // no participation to measure (a cutoff below every mode)
  if (loads.cols() == 0) {
    const Eigen::Index kept = count > 0 ? std::min<Eigen::Index>(count, pool.eigenvalues.size()) : pool.eigenvalues.size();
    return Modes{pool.eigenvalues.head(kept), pool.shapes.leftCols(kept)};
  }
  Eigen::MatrixXd participation = (pool.shapes.transpose() * loads).cwiseAbs();
  for (Eigen::Index j = 0; j < participation.cols(); ++j) {
    const double largest = participation.col(j).maxCoeff();
    if (largest > 0.0) participation.col(j) /= largest;
  }
  std::vector<Eigen::Index> kept;
  Eigen::Index i = 0;
  for (; i < participation.rows() && (count <= 0 || static_cast<int>(kept.size()) < count); ++i)
    if (participation.row(i).maxCoeff() > relative_tolerance) kept.push_back(i);
  if (num_skipped) *num_skipped = static_cast<int>(i) - static_cast<int>(kept.size());
  Modes modes;
  modes.eigenvalues.resize(static_cast<Eigen::Index>(kept.size()));
  modes.shapes.resize(pool.shapes.rows(), static_cast<Eigen::Index>(kept.size()));
  for (std::size_t k = 0; k < kept.size(); ++k) {
    modes.eigenvalues[static_cast<Eigen::Index>(k)] = pool.eigenvalues[kept[k]];
    modes.shapes.col(static_cast<Eigen::Index>(k)) = pool.shapes.col(kept[k]);
  }
  return modes;
}

ReducedBasis make_reduced_basis(const SparseMatrix& mass, const BasisParts& parts, double drop_tolerance) {
  MYOFEM_PROFILE_SCOPE("reduction.orthonormalize");
  ReducedBasis basis;
  basis.num_modes =
      static_cast<int>(m_orthonormal_append(mass, parts.modes.shapes, drop_tolerance, basis.set).size());
  if (basis.num_modes != parts.modes.shapes.cols())
    throw std::invalid_argument("make_reduced_basis: the modes are not independent");
  basis.mode_omega2 = parts.modes.eigenvalues;
  basis.num_corrections = add_corrections(mass, parts.corrections, basis, drop_tolerance);
  const int derivatives = static_cast<int>(m_orthonormal_append(mass, parts.derivatives, drop_tolerance, basis.set).size());
  basis.num_derivatives = derivatives;
  basis.num_dropped += static_cast<int>(parts.derivatives.cols()) - derivatives;
  return basis;
}

int add_corrections(const SparseMatrix& mass, const Eigen::MatrixXd& corrections, ReducedBasis& basis,
                    double drop_tolerance) {
  if (basis.num_derivatives > 0)
    throw std::logic_error("add_corrections: corrections come before the derivatives");
  const int kept = static_cast<int>(m_orthonormal_append(mass, corrections, drop_tolerance, basis.set).size());
  basis.num_corrections += kept;
  basis.num_dropped += static_cast<int>(corrections.cols()) - kept;
  return kept;
}

}  // namespace myofem::solve
