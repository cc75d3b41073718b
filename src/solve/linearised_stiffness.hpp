#pragma once
/// @file linearised_stiffness.hpp
/// The tangent stiffness of a SecondOrderSystem at a state (its symmetric
/// part \f$ K_s \f$), factorised once by sparse Cholesky, and what a reduced
/// basis is built from with it: the lowest modes of
/// \f$ K_s \phi = \omega^2 M \phi \f$ (shift-invert Lanczos with that
/// factorisation, or dense for small systems) and static responses
/// \f$ K_s^{-1} f \f$. A \f$ K_s \f$ that is only semi-definite (a body
/// nothing holds: rigid motions) is factorised shifted, \f$ K_s - \sigma M \f$
/// with a small \f$ \sigma < 0 \f$; its static responses are then those of
/// the shifted matrix.

#include <Eigen/Core>

#include <memory>

#include "solve/modal_analysis.hpp"
#include "solve/second_order_system.hpp"
#include "solve/sparse_cholesky.hpp"

namespace myofem::solve {

class LinearisedStiffness {
 public:
  /// Evaluates the tangents at (time, u, v) and factorises K_s (or K_s - sigma M).
  /// @param[in] system only a reference is kept (it must outlive this)
  /// @param[in] analysed if not null, a LinearisedStiffness of the same
  ///            system whose factorisation's analysis (ordering) is taken
  ///            instead of computing it again
  /// @throws SolverError when K_s is indefinite (an unstable state: no modes to keep)
  LinearisedStiffness(const SecondOrderSystem& system, double time, const Eigen::VectorXd& displacement,
                      const Eigen::VectorXd& velocity, const LinearisedStiffness* analysed = nullptr);

  /// The same at another state, into this one's matrices and factor: no
  /// allocation (a 30,000-DOF factor is hundreds of MB the kernel would
  /// zero again). Throws like the constructor; this is then unusable.
  void relinearise(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity);

  /// K_s, dyne/cm, in mass()'s pattern.
  const SparseMatrix& stiffness() const { return m_stiffness; }
  /// -df/dv at the state, dyne s/cm (not symmetrised).
  const SparseMatrix& damping() const { return m_damping; }
  /// sigma, 1/s^2: 0 when K_s is positive definite.
  double shift() const { return m_shift; }

  /// The `count` lowest modes, omega^2 ascending, M-orthonormal shapes.
  /// Dense below a few hundred DOFs (or for most of the spectrum), else
  /// shift-invert Lanczos on the factorisation. Throws SolverError when
  /// Lanczos does not converge.
  Modes lowest_modes(int count) const;
  /// The modes with omega below `cutoff_omega` (rad/s), at most `max_count`
  /// of them (then the lowest max_count): Lanczos with a doubling count until
  /// one lies above the cutoff.
  Modes modes_below(double cutoff_omega, int max_count) const;

  /// K_s^-1 f (of the shifted matrix when shift() != 0), n.
  Eigen::VectorXd static_response(const Eigen::VectorXd& load) const;

 private:
  void linearise(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity);

  const SecondOrderSystem& m_system;
  SparseMatrix m_stiffness, m_damping;
  double m_shift = 0.0;
  SparseCholesky m_factor;
};

}  // namespace myofem::solve
