#pragma once
/// @file second_order_system.hpp
/// The semi-discrete equations of motion the integrators solve, on the free
/// DOFs:
/// \f[ M \ddot u = f(t, u, \dot u) = R(t, u, \dot u) - f_{int}(u) - C \dot u \f]
/// with a constant mass matrix M. Implementations add up their force
/// contributors (elements, fibers, tendons, gravity, damping) into f and their
/// Jacobians into the tangent matrices.

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace myofem::solve {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;

  /// Number of free DOFs n.
  virtual int size() const = 0;

  /// The constant mass matrix, n x n, g (both triangles stored). Its pattern
  /// contains the patterns of the tangent matrices below. The pattern may
  /// grow during tangents(), by explicit zeros only (contact that reaches
  /// new node pairs between bodies; M's values never change): tangents()
  /// then resizes the matrices it is given to it. Callers that keep a
  /// pattern of their own must check it after tangents() (the reduced
  /// Newton solver follows it; CVODE's KLU refuses it).
  virtual const SparseMatrix& mass() const = 0;

  /// Net force f(t, u, v) = R - f_int - C v, dyne.
  /// @param[in] time s
  /// @param[in] displacement u, n, cm
  /// @param[in] velocity v, n, cm/s
  /// @param[out] force n, sized by the caller
  /// Throws SolverError when the state is unphysical (e.g. an inverted element).
  virtual void force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                     Eigen::VectorXd& force) const = 0;

  /// Tangents of the net force: stiffness = -df/du (dyne/cm) and
  /// damping = -df/dv (dyne s/cm), both written into matrices with the
  /// pattern of mass() (values overwritten; the pattern kept, or made that
  /// of a grown mass(), see above).
  virtual void tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                        SparseMatrix& stiffness, SparseMatrix& damping) const = 0;

  /// Whether the tangents are symmetric (so the Newton matrix
  /// M + gamma D + gamma^2 K is symmetric and may be factorised by Cholesky).
  virtual bool symmetric_tangents() const = 0;
};

}  // namespace myofem::solve
