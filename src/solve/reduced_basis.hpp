#pragma once
/// @file reduced_basis.hpp
/// A reduced basis \f$ \Phi \f$ (n x r) for a Galerkin projection: the
/// lowest modes of the linearised model, then static corrections (responses
/// \f$ K^{-1} f \f$ to the loads the model sees, which a few modes cannot
/// follow), then modal derivatives; M-orthonormalised in that order, so the
/// modes are kept exactly and a vector already in the span is dropped.

#include <Eigen/Core>

#include "solve/m_orthonormal.hpp"
#include "solve/modal_analysis.hpp"
#include "solve/second_order_system.hpp"

namespace myofem::solve {

/// What a basis is made of.
struct BasisParts {
  Modes modes;                  ///< M-orthonormal shapes and their omega^2
  Eigen::MatrixXd corrections;  ///< n x k (static responses, the linearisation point...), any scale
  Eigen::MatrixXd derivatives;  ///< n x d, any scale
};

struct ReducedBasis {
  MOrthonormalSet set;         ///< \f$ \Phi \f$ (n x r, M-orthonormal) and \f$ M \Phi \f$
  Eigen::VectorXd mode_omega2; ///< the kept modes' omega^2, 1/s^2 (their columns come first)
  int num_modes = 0;           ///< columns from the modes
  int num_corrections = 0;     ///< columns from corrections
  int num_derivatives = 0;     ///< columns from derivatives
  int num_dropped = 0;         ///< corrections and derivatives already in the span (dropped)

  const Eigen::MatrixXd& vectors() const { return set.vectors; }
  int size() const { return static_cast<int>(set.vectors.cols()); }
  /// The coordinates of the M-orthogonal projection of u onto the basis, \f$ \Phi^T M u \f$.
  Eigen::VectorXd coordinates_of(const Eigen::VectorXd& displacement) const {
    return set.mass_vectors.transpose() * displacement;
  }
};

/// The lowest `count` modes of `pool` that some load excites: mode i's
/// participation in load j is |phi_i^T f_j| over the largest of any mode in
/// load j; a mode whose participation in every load is at most
/// `relative_tolerance` is skipped (by the scene's symmetry no load moves it:
/// it stays at rest in the full model too). Fewer than `count` when the pool
/// holds fewer excited modes.
/// @param[in] loads n x k, dyne (any scale per column)
/// @param[in] count at most this many; <= 0: every excited mode of the pool
/// @param[out] num_skipped if not null: the modes skipped below the last one kept
Modes excited_modes(const Modes& pool, const Eigen::MatrixXd& loads, int count, double relative_tolerance = 1e-8,
                    int* num_skipped = nullptr);

/// Orders and M-orthonormalises the parts (see m_orthonormal_append).
/// @param[in] drop_tolerance relative M-norm below which a vector counts as in the span
ReducedBasis make_reduced_basis(const SparseMatrix& mass, const BasisParts& parts, double drop_tolerance = 1e-8);

/// Appends more corrections (n x c) to a basis; returns how many were kept.
int add_corrections(const SparseMatrix& mass, const Eigen::MatrixXd& corrections, ReducedBasis& basis,
                    double drop_tolerance = 1e-8);

}  // namespace myofem::solve
