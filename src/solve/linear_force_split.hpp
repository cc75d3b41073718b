#pragma once
/// @file linear_force_split.hpp
/// A SecondOrderSystem's net force split into a part linear in the state,
/// with constant matrices, and the rest:
/// \f[ f(t, u, v) = f_0 - K_0 u - C_0 v + g(t, u, v). \f]
/// A Galerkin projection onto a basis \f$ \Phi \f$ then projects the linear
/// part once (\f$ \Phi^T K_0 \Phi \f$, small and dense) and evaluates only g
/// on the full mesh at each step. For a linear elastic body K_0 is its
/// stiffness, C_0 its Rayleigh damping and g the nodal forces (fibers,
/// tendons, contact), which touch few entries.

#include <Eigen/Core>

#include "solve/second_order_system.hpp"

namespace myofem::solve {

class LinearForceSplit {
 public:
  virtual ~LinearForceSplit() = default;

  /// K_0, dyne/cm, n x n (may have no entries: an elastic force that is not linear lives in g).
  virtual const SparseMatrix& linear_stiffness() const = 0;
  /// C_0, dyne s/cm, n x n (may have no entries).
  virtual const SparseMatrix& linear_damping() const = 0;
  /// f_0, dyne, n.
  virtual const Eigen::VectorXd& constant_force() const = 0;

  /// g(t, u, v), dyne: written into `force` (sized by the caller, n).
  virtual void remainder_force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                               Eigen::VectorXd& force) const = 0;
  /// -dg/du and -dg/dv into `stiffness` and `damping`: n x n matrices of any
  /// pattern, owned by the caller and kept between calls. Their values are
  /// overwritten; entries missing from their patterns are inserted, so that
  /// their patterns can stay those of g alone (few entries).
  virtual void remainder_tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                  SparseMatrix& stiffness, SparseMatrix& damping) const = 0;
};

}  // namespace myofem::solve
