#pragma once
/// @file subspace_equilibrium.hpp
/// Static equilibrium f(t, u, 0) = 0 by Newton's method whose steps build a
/// reduced basis: at each iteration the Galerkin equilibrium in the basis'
/// span (Newton in its few coordinates, else pseudo-transient continuation
/// there: cheap, the reduced system is small and dense), then one Newton step
/// of the full model from it, K(u)^-1 f(u) with the full tangent there, joins
/// the basis. It ends when that step moves no DOF by more than `tolerance`
/// times the largest displacement (or stalls at the Galerkin solves'
/// accuracy); near the end the last tangent measures the step, so the
/// iterate that ends it is not factorised. The continuation in the span carries the
/// globalisation a full continuation would (a body held by slack tendons
/// falls until they catch it) at the cost of a few full factorisations; the
/// basis keeps the path's shapes and ends with the equilibrium in its span.

#include <Eigen/Core>

#include <memory>

#include "solve/linear_force_split.hpp"
#include "solve/growing_projection.hpp"
#include "solve/linearised_stiffness.hpp"
#include "solve/newton_equilibrium.hpp"
#include "solve/reduced_basis.hpp"
#include "solve/second_order_system.hpp"

namespace myofem::solve {

struct SubspaceEquilibriumOptions {
  double tolerance = 1e-10;  ///< the last Newton step, relative to |u|_inf
  /// ... or a step at most this (relative) that is over half the step
  /// before: the steps have stalled at the Galerkin solves' accuracy
  double stall_tolerance = 1e-8;
  int max_iterations = 40;   ///< full Newton steps
  NewtonOptions newton;      ///< for the Galerkin equilibria (force_scale: dyne)
  /// If not null, the system whose tangent gives the full Newton steps
  /// (same size and mass as `system`; its force is not used): a tangent
  /// stiffer where the exact one lets a step run (model/slack_tendon_tangent).
  /// The equilibrium is `system`'s either way; the returned tangent is then this one's.
  const SecondOrderSystem* step_tangents = nullptr;
};

struct SubspaceEquilibrium {
  Eigen::VectorXd displacement;  ///< n, cm
  int iterations = 0;            ///< full Newton steps taken (and added to the basis)
  bool converged = false;
  /// The last tangent factorised, at the last iterate a step was taken
  /// from (null where that tangent was not definite and `fallback` gave the step) ...
  std::unique_ptr<LinearisedStiffness> tangent;
  /// ... |displacement - that iterate|_inf / |displacement|_inf
  double tangent_offset = 0.0;
  /// ... and that iterate, n (empty without a tangent)
  Eigen::VectorXd tangent_state;
};

/// The Galerkin equilibrium in the span of `basis`: Newton in the
/// coordinates from the projection of `initial`, else continuation; the full
/// displacement. Throws SolverError when neither finds one. `projections`
/// (may be null) carry the split's projection from one call to the next.
Eigen::VectorXd galerkin_equilibrium(const SecondOrderSystem& system, const LinearForceSplit* split, double time,
                                     const ReducedBasis& basis, const Eigen::VectorXd& initial,
                                     const NewtonOptions& newton, SplitProjections* projections = nullptr);

/// See the file comment. `basis` grows by the Newton steps (as corrections);
/// it must not be empty. `fallback` (may be null) gives the step where the
/// tangent at an iterate is not definite. Throws SolverError when a Galerkin
/// equilibrium cannot be found; returns converged = false when the
/// iterations run out. `projections` (may be null; made here for `split`
/// when null) project the split's linear part column by column as the basis grows.
SubspaceEquilibrium subspace_equilibrium(const SecondOrderSystem& system, const LinearForceSplit* split, double time,
                                         ReducedBasis& basis, const Eigen::VectorXd& initial,
                                         const LinearisedStiffness* fallback,
                                         const SubspaceEquilibriumOptions& options = {},
                                         SplitProjections* projections = nullptr);

}  // namespace myofem::solve
