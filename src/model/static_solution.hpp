#pragma once
/// @file static_solution.hpp
/// What `myofem static` computes: the model's equilibrium at the scene's
/// activation at t = 0 (loads and activation ramped together; a dynamic
/// [joint]'s body hanging on the muscle), on all nodes, with the joint's
/// angle and how deep the colliders were entered.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "contact/contact_set.hpp"
#include "model/model.hpp"

namespace myofem::model {

/// How deep one [[collider]] was entered at the equilibrium.
struct ColliderPenetration {
  std::string name;
  bool with_surfaces = false;  ///< embedded surface vertices collide too
  contact::Penetration depth;  ///< cm
};

struct StaticSolution {
  Eigen::VectorXd displacement;  ///< full 3n, cm (zero at fixed DOFs)
  /// rad, with a [joint]: the angle the muscle holds a dynamic joint's body
  /// at, or the angle a kinematic one follows the muscle's end to.
  std::optional<double> joint_angle;
  /// One per [[collider]] (model.contact's order), empty without colliders.
  std::vector<ColliderPenetration> penetrations;
};

/// Throws SolverError when no equilibrium is found.
StaticSolution solve_static(const Model& model);

}  // namespace myofem::model
