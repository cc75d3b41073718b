#pragma once
/// @file static_equilibrium.hpp
/// The static equilibrium of a scene's model under its loads (gravity, nodal
/// loads), fibers at a constant activation, tendons and contact: what
/// `myofem static` reports and what `myofem modes` linearises about.

#include <Eigen/Core>

#include <optional>

#include "model/model.hpp"

namespace myofem::model {

/// Whether the model is linear elastic with constant loads only (no fibers,
/// tendons, contact or large-deformation elasticity): one linear solve.
bool is_linear_elastic(const Model& model);

/// Free displacements at equilibrium, cm. Linear models: one sparse Cholesky
/// solve. Otherwise Newton, ramping the loads and the activation together
/// from zero; an increment that fails is halved (down to 1/1024), and then
/// pseudo-transient continuation goes to the full loads. Throws
/// SolverError when no equilibrium is found.
Eigen::VectorXd static_equilibrium(const Model& model, double activation);

/// The equilibrium of the muscle and a dynamic [joint]'s body together.
struct JointedEquilibrium {
  Eigen::VectorXd displacement;  ///< the muscle's free DOFs, cm
  double angle = 0.0;            ///< the joint's, rad
};

/// The muscle and the hinged body it holds (coupling = "dynamic"), with the
/// body's gravity and hand load and the joint's limits: Newton from the
/// muscle's own equilibrium at the initial angle, else pseudo-transient
/// continuation (the body swings until the muscle or a limit holds it).
/// Throws SolverError when no equilibrium is found.
JointedEquilibrium jointed_static_equilibrium(const Model& model, double activation);

/// The equilibrium `static` reports and `modes` linearises about.
struct Equilibrium {
  Eigen::VectorXd displacement;  ///< the muscle's free DOFs, cm
  /// rad: a dynamic [joint]'s angle, a state of the equilibrium; empty
  /// without a joint or with a kinematic one (its angle follows the
  /// muscle's end: follow_angle).
  std::optional<double> joint_angle;
};

/// The muscle with the body a dynamic [joint] hangs on it
/// (jointed_static_equilibrium), else the muscle alone (static_equilibrium).
/// Throws SolverError when no equilibrium is found.
Equilibrium model_equilibrium(const Model& model, double activation);

}  // namespace myofem::model
