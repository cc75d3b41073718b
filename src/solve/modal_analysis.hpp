#pragma once
/// @file modal_analysis.hpp
/// Lowest natural frequencies of K phi = omega^2 M phi by shift-invert Lanczos
/// (Spectra), with the shifted matrix factorised by sparse Cholesky. Never
/// dense: memory stays linear in the mesh.

#include <Eigen/Core>

#include "fem/elastic_body.hpp"
#include "solve/second_order_system.hpp"

namespace myofem::solve {

struct Modes {
  Eigen::VectorXd eigenvalues;   ///< omega^2 ascending, 1/s^2 (rigid modes ~0)
  Eigen::MatrixXd shapes;        ///< free DOFs x count, M-orthonormal columns
  /// Frequencies in Hz, sqrt(max(omega^2, 0)) / (2 pi).
  Eigen::VectorXd frequencies_hz() const;
};

/// The `count` lowest modes of the body with its fixed DOFs held.
/// Throws SolverError when Lanczos does not converge.
Modes lowest_modes(const fem::ElasticBody& body, int count);

/// The `count` lowest modes of K phi = omega^2 M phi for symmetric K and SPD
/// M (free DOFs). K - sigma M must be positive definite for a shift sigma a
/// little below zero: K may be semi-definite (rigid modes), not indefinite.
Modes lowest_modes(const SparseMatrix& stiffness, const SparseMatrix& mass, int count);

}  // namespace myofem::solve
