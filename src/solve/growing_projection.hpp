#pragma once
/// @file growing_projection.hpp
/// \f$ \Phi^T A \Phi \f$ of one sparse matrix A while a basis grows by
/// appended columns, as it does in a subspace iteration and while a reduced
/// basis is built (modes, then corrections, refinements, derivatives). Only
/// the k new columns are multiplied by A: O(nnz(A) k + n r k) per growth
/// instead of O(nnz(A) r + n r^2) for projecting afresh. At 4,515 DOFs the
/// fresh projections of the elastic stiffness and damping at each of the
/// basis build's 25 Galerkin solves were its largest cost.

#include <Eigen/Core>

#include "solve/linear_force_split.hpp"
#include "solve/second_order_system.hpp"

namespace myofem::solve {

class GrowingProjection {
 public:
  /// @param[in] matrix n x n (reference kept: it must outlive this)
  explicit GrowingProjection(const SparseMatrix& matrix);

  const SparseMatrix& matrix() const { return *m_matrix; }
  /// \f$ \Phi^T A \Phi \f$, r x r. A basis whose leading columns are not
  /// exactly those of the previous call's is projected afresh.
  const Eigen::MatrixXd& project(const Eigen::MatrixXd& basis);
  /// Columns multiplied by A so far (for tests: each once while the basis grows).
  long columns_multiplied() const { return m_columns_multiplied; }

 private:
  const SparseMatrix* m_matrix;
  bool m_symmetric;
  Eigen::MatrixXd m_basis;       // the columns projected so far
  Eigen::MatrixXd m_projection;  // their projection
  long m_columns_multiplied = 0;
};

/// The projections of a LinearForceSplit's constant matrices (K_0, C_0),
/// shared by the ProjectedSystems made on a growing basis.
struct SplitProjections {
  explicit SplitProjections(const LinearForceSplit& split)
      : stiffness(split.linear_stiffness()), damping(split.linear_damping()) {}
  /// Whether these project `split`'s matrices (the same objects).
  bool of(const LinearForceSplit& split) const {
    return &stiffness.matrix() == &split.linear_stiffness() && &damping.matrix() == &split.linear_damping();
  }
  GrowingProjection stiffness, damping;
};

}  // namespace myofem::solve
