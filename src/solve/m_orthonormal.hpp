#pragma once
/// @file m_orthonormal.hpp
/// Orthonormalisation of a set of vectors in the mass inner product
/// \f$ \langle a, b \rangle_M = a^T M b \f$, so that a basis \f$ \Phi \f$ of
/// them has \f$ \Phi^T M \Phi = I \f$: the reduced mass matrix of a Galerkin
/// projection onto it is the identity.

#include <Eigen/Core>

#include <vector>

#include "solve/second_order_system.hpp"

namespace myofem::solve {

/// An M-orthonormal set and M times it (what projections onto it need).
struct MOrthonormalSet {
  Eigen::MatrixXd vectors;       ///< n x k, M-orthonormal
  Eigen::MatrixXd mass_vectors;  ///< M vectors, n x k
};

/// Appends `columns` to `set`, each orthogonalised against the set by
/// classical Gram-Schmidt in the M inner product, twice (one pass loses
/// orthogonality as the columns approach dependence), and normalised. A
/// column whose M-norm falls below `drop_tolerance` times its own before
/// orthogonalisation lies in the span already and is dropped, as are zero
/// columns (and columns that are not finite). The vectors already in the set are never changed.
/// @param[in] mass M, n x n, symmetric positive definite (both triangles stored)
/// @param[in] columns n x c
/// @param[in] drop_tolerance relative, in (0, 1)
/// @param[in,out] set n x k before, n x (k + kept) after
/// @return the indices (into columns) of the columns kept, ascending
std::vector<int> m_orthonormal_append(const SparseMatrix& mass, const Eigen::MatrixXd& columns, double drop_tolerance,
                                      MOrthonormalSet& set);

}  // namespace myofem::solve
