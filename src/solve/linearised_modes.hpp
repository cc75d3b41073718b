#pragma once
/// @file linearised_modes.hpp
/// Natural frequencies and damping of a SecondOrderSystem linearised about a
/// state (u, v): small motions obey M w'' + D w' + K w = 0 with K = -df/du
/// and D = -df/dv, so the modes solve (lambda^2 M + lambda D + K) phi = 0.
/// Undamped: K_s phi = omega^2 M phi with K_s the symmetric part of K.
/// Damped: the quadratic problem, dense, as the 2n first-order eigenproblem.

#include <Eigen/Core>

#include <complex>
#include <vector>

#include "solve/second_order_system.hpp"

namespace myofem::solve {

/// Largest free DOF count the dense solvers take (the damped problem is a
/// 2n x 2n nonsymmetric eigenproblem, O(n^3) time, O(n^2) memory).
inline constexpr int max_dense_modal_dofs = 1500;

/// One undamped mode's counterpart in the damped problem. A lightly damped
/// mode is a conjugate pair lambda = -zeta omega +- i omega sqrt(1 - zeta^2);
/// an overdamped one is two real roots with lambda1 lambda2 = omega^2 and
/// lambda1 + lambda2 = -2 zeta omega. NaN where no eigenvalue pairs with it.
struct DampedMode {
  double natural_omega = 0.0;  ///< |lambda| (or sqrt(lambda1 lambda2)), rad/s
  double damped_omega = 0.0;   ///< Im lambda, rad/s (0 when overdamped)
  double damping_ratio = 0.0;  ///< zeta = -Re lambda / |lambda| (or the real pair's)
};

struct LinearisedModes {
  Eigen::VectorXd undamped_omega2;  ///< omega^2 of the symmetric part, ascending, 1/s^2
  Eigen::MatrixXd shapes;           ///< free DOFs x count, M-orthonormal
  /// |K - K^T|_F / |K|_F: 0 when K is symmetric; otherwise the undamped
  /// frequencies are of its symmetric part (the damped problem uses K itself).
  double stiffness_asymmetry = 0.0;
  /// Damped problem (empty unless asked for): its eigenvalues with
  /// Im lambda >= 0, ascending |lambda|, 1/s; and per undamped mode
  /// (`count`) its damped counterpart.
  Eigen::VectorXcd eigenvalues;
  std::vector<DampedMode> damped;
  /// trace(K) / trace(M), 1/s^2: the spectrum's scale (its mean, for a
  /// lumped mass), against which an eigenvalue is zero.
  double omega2_scale = 0.0;

  Eigen::VectorXd undamped_hz() const;
};

/// The `count` lowest modes of `system` linearised at (time, u, v). Dense up
/// to max_dense_modal_dofs free DOFs; beyond, the undamped modes only, by
/// sparse shift-invert Lanczos (needs the symmetric part of K positive
/// semi-definite). Throws SolverError when M is not positive definite, or
/// for the damped problem beyond the dense limit.
LinearisedModes linearised_modes(const SecondOrderSystem& system, double time, const Eigen::VectorXd& displacement,
                                 const Eigen::VectorXd& velocity, int count, bool damped);

/// The eigenvalues of rigid-body motions nothing holds come out as
/// round-off (+-1e-12 of the scale); the lowest `num_rigid` undamped ones
/// within 1e-9 omega2_scale of zero are set to exactly 0 (a motion that the
/// linearisation does resist, e.g. a rotation of a body under tension, keeps
/// its value), and their damped counterparts to 0 Hz with no damping ratio
/// (nan). Returns how many were.
int zero_rigid_modes(LinearisedModes& modes, int num_rigid);

/// The quadratic eigenproblem's eigenvalues and displacement parts of the
/// eigenvectors (columns), Im lambda >= 0 only (one of each conjugate pair).
struct QuadraticEigen {
  Eigen::VectorXcd eigenvalues;
  Eigen::MatrixXcd shapes;
};
QuadraticEigen quadratic_eigen(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                               const Eigen::MatrixXd& stiffness);

/// Pairs each of the first `count` undamped modes (M-orthonormal `modes`, all
/// n columns) with its damped eigenvalues: nearest first to the roots of the
/// mode's own lambda^2 + (phi^T D phi) lambda + phi^T K phi (exact for
/// proportional damping), among the eigenvectors phi takes part in; each mode
/// takes one complex eigenvalue or two real ones.
std::vector<DampedMode> pair_damped_modes(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                                          const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& modes,
                                          const QuadraticEigen& damped, int count);

}  // namespace myofem::solve
