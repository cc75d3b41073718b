#pragma once
/// @file reduction_problem.hpp
/// What ReducedModel needs to know of the model it reduces, beyond the
/// equations it projects: the loads whose static responses join the basis,
/// the system with the fibers at full activation (the refinement), the
/// static solver's equilibrium (the fallback linearisation point), the
/// scale of the forces and of the body. One muscle (MuscleReduction, with
/// or without a dynamic [joint]) and a scene of several muscles
/// (MusclesReduction) answer it; the basis is built the same way for both.

#include <Eigen/Core>

#include <memory>
#include <vector>

#include "scene/reduction_settings.hpp"
#include "solve/linear_force_split.hpp"
#include "solve/second_order_system.hpp"

namespace myofem::model {

struct Model;

/// A system with its fibers held at full activation, and its force split (or null).
struct ActiveSystem {
  std::shared_ptr<const solve::SecondOrderSystem> system;
  const solve::LinearForceSplit* split = nullptr;  ///< of *system, or null
  std::shared_ptr<const solve::LinearForceSplit> split_owner;  ///< the split where it is not the system itself
};

class ReductionProblem {
 public:
  virtual ~ReductionProblem() = default;

  /// [reduction], its cutoff resolved.
  virtual const scene::ReductionSettings& settings() const = 0;
  /// The correction loads (correction_loads.hpp) at the system's state, at
  /// t = 0: the system's DOFs x k, dyne (any scale).
  virtual Eigen::MatrixXd correction_loads(const Eigen::VectorXd& state) const = 0;
  /// The scale of the forces for Newton's convergence test, dyne.
  virtual double force_scale() const = 0;
  /// Whether any fibers pull (the refinement at full activation then runs).
  virtual bool has_fibers() const = 0;
  /// The same system with every fiber at full activation.
  virtual ActiveSystem at_full_activation() const = 0;
  /// The static equilibrium at t = 0 by the static solver (load stepping and
  /// continuation), a state of the system. Throws SolverError.
  virtual Eigen::VectorXd static_equilibrium() const = 0;
  /// The rest mesh's extent (its bounding box's diagonal), cm.
  virtual double extent() const = 0;
  /// Where the loading has kinks up to `duration` (the integrator restarts there), s.
  virtual std::vector<double> loading_kinks(double duration) const = 0;
  /// The single muscle's model, for what only one muscle has (cubature); null for several.
  virtual const Model* single_muscle() const { return nullptr; }
};

}  // namespace myofem::model
