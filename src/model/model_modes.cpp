#include "model/model_modes.hpp"

#include "model/dynamics.hpp"
#include "model/muscles_modes.hpp"
#include "model/rigid_restraints.hpp"
#include "model/static_equilibrium.hpp"
#include "util/errors.hpp"
#include "util/number_format.hpp"

namespace myofem::model {

namespace {

/// The state linearised about: free displacements and velocities, cm, cm/s.
struct LinearisationPoint {
  double time = 0.0;
  Eigen::VectorXd displacement, velocity;
  std::string at_rest_because;
};

/// What was linearised, for the listing's header.
std::string linearisation_summary(const scene::Scene& scene, const Model& model, const ModesQuery& query,
                                  double activation) {
  std::string what = query.elastic_only ? "the elastic body alone (no fibers, tendons, contact, loads)"
                     : query.time ? "the model `simulate` integrates, about its state at t = " +
                                        format_number(*query.time) + " s"
                                  : "the model `simulate` integrates, about the static equilibrium";
  if (!query.elastic_only) {
    if (model.fibers) what += ", fibers at activation " + format_number(activation);
    if (model.tendons.num_tendons() > 0) what += ", " + std::to_string(model.tendons.num_tendons()) + " tendons";
    if (model.contact) what += ", contact";
    if (model.operators->nonlinear) what += ", " + std::string(choice_name(scene.material_model)) + " elasticity";
    if (model.joint)
      what += model.joint->dynamic ? ", with the [joint]'s body on its hinge (its angle one more DOF)"
                                   : " (the kinematic [joint] only follows the muscle: left out)";
  }
  return what;
}

/// The state `simulate` reaches at `time` (its dense output there): the
/// muscle's, or with `with_joint` the whole state, the joint's angle last.
LinearisationPoint simulated_state(const scene::Scene& scene, const Model& model, double time, bool with_joint) {
  const Dynamics dynamics(model);
  LinearisationPoint point;
  dynamics.integrate(scene.simulation.integrator, time, time,
                     [&](double t, const Eigen::VectorXd& state, const Eigen::VectorXd& velocity) {
                       point.time = t;
                       point.displacement = with_joint ? state : dynamics.muscle_part(state);
                       point.velocity = with_joint ? velocity : dynamics.muscle_part(velocity);
                     });
  return point;
}

/// The static equilibrium as a state of the linearised system (rest for a
/// linear elastic model, whose modes do not depend on its loads).
LinearisationPoint equilibrium_state(const Model& model, const ModesQuery& query, double activation, int num_dofs,
                                     const std::string& free_motions) {
  LinearisationPoint point;
  point.displacement = Eigen::VectorXd::Zero(num_dofs);
  point.velocity = Eigen::VectorXd::Zero(num_dofs);
  if (query.elastic_only || is_linear_elastic(model)) return point;
  if (!free_motions.empty()) {
    // no equilibrium to find: a load along a free motion has none, and one
    // without is not unique
    point.at_rest_because = free_motions;
    return point;
  }
  try {
    const Equilibrium equilibrium = model_equilibrium(model, activation);
    if (equilibrium.joint_angle)
      point.displacement << equilibrium.displacement, *equilibrium.joint_angle - model.joint->initial_angle;
    else
      point.displacement = equilibrium.displacement;
  } catch (const SolverError& e) {
    // a body nothing holds against its loads (free, under gravity) has no
    // equilibrium: its modes about the rest state are still meaningful
    point.at_rest_because = e.what();
  }
  return point;
}

}  // namespace

void check_modes_query(const std::string& file, bool has_fibers, const ModesQuery& query, int num_dofs) {
  if (query.count >= num_dofs)
    throw InputError(file, 0, "--count " + std::to_string(query.count) + ": the model has only " +
                                  std::to_string(num_dofs) + " free DOFs");
  if (query.damped && num_dofs > solve::max_dense_modal_dofs)
    throw InputError(file, 0, "--damped/--spectrum: the damped eigenproblem is solved densely, for at most " +
                                  std::to_string(solve::max_dense_modal_dofs) + " free DOFs; this model has " +
                                  std::to_string(num_dofs));
  if (query.activation && !has_fibers)
    throw InputError(file, 0, "--activation: the scene has no [muscle] fibers to activate");
  if (query.activation && query.time)
    throw InputError(file, 0, "--activation and --time: at --time the activation is the scene's");
  if (query.elastic_only && (query.activation || query.time))
    throw InputError(file, 0, "--elastic: the body alone is linearised at rest (no --activation or --time)");
}

ModelModes model_modes(const scene::Scene& scene, const Model& model, const ModesQuery& query) {
  if (model.has_muscles()) return muscles_modes(scene, model, query);
  const fem::ElasticBody& body = *model.body;
  // a dynamic [joint]'s body is part of the motion: its angle is one more DOF
  const bool with_joint = model.joint && model.joint->dynamic && !query.elastic_only;
  ModelModes result;
  result.num_dofs = body.dofs().num_free() + (with_joint ? 1 : 0);
  check_modes_query(scene.file, model.fibers.has_value(), query, result.num_dofs);
  result.activation = query.activation ? *query.activation : model.activation_at(query.time.value_or(0.0));
  result.linearised = linearisation_summary(scene, model, query, result.activation);

  // the elastic body alone: its Rayleigh damping, no fibers, tendons, contact or loads
  MuscleSystem muscle_system = query.elastic_only
                                   ? MuscleSystem(body, *model.operators, std::nullopt, {},
                                                  muscle::Activation(muscle::PiecewiseLinear::constant(0.0)))
                               : query.time ? model.system()
                                            : model.system_with_activation(result.activation);
  std::optional<JointedMuscleSystem> jointed;
  if (with_joint) jointed.emplace(model.jointed(std::move(muscle_system)));
  const solve::SecondOrderSystem& system = jointed ? static_cast<const solve::SecondOrderSystem&>(*jointed)
                                                   : muscle_system;
  const auto free = free_rigid_motions(model, query.elastic_only);
  for (const auto& motions : free) result.num_rigid += motions.count();
  if (result.num_rigid > 0) result.free_motions = free_motions_phrase(model, free);
  const LinearisationPoint point =
      query.time ? simulated_state(scene, model, *query.time, with_joint)
                 : equilibrium_state(model, query, result.activation, result.num_dofs, result.free_motions);
  result.at_rest_because = point.at_rest_because;
  result.modes = solve::linearised_modes(system, point.time, point.displacement, point.velocity, query.count,
                                         query.damped);
  result.num_zero = solve::zero_rigid_modes(result.modes, result.num_rigid);
  return result;
}

}  // namespace myofem::model
