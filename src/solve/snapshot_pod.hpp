#pragma once
/// @file snapshot_pod.hpp
/// Proper orthogonal decomposition (the method of snapshots, Sirovich 1987)
/// of the part of a set of snapshots that a basis misses: the directions a
/// reduced basis must gain to reproduce states it has seen (a training
/// run's, Kerschen et al. 2005), in the mass inner product, so that the
/// basis stays M-orthonormal and the error measure is the kinetic one.

#include <Eigen/Core>

#include "solve/m_orthonormal.hpp"
#include "solve/second_order_system.hpp"

namespace myofem::solve {

/// The snapshots' residual R = S - Phi Phi^T M S against the M-orthonormal
/// `basis` (may be empty), decomposed: the left singular vectors of R (in
/// the M inner product) whose singular value exceeds `tolerance` times the
/// largest singular value of S itself, largest first, at most `max_vectors`.
/// They are M-orthonormal and M-orthogonal to the basis (to roundoff).
/// @param[in] snapshots n x m (cm; any scale, the same for all)
/// @param[in] tolerance relative, in (0, 1)
/// @return n x k, k <= min(m, max_vectors)
Eigen::MatrixXd residual_pod(const SparseMatrix& mass, const MOrthonormalSet& basis, const Eigen::MatrixXd& snapshots,
                             double tolerance, int max_vectors = 1 << 30);

}  // namespace myofem::solve
