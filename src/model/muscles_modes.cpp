#include "model/muscles_modes.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

#include "model/dynamics.hpp"
#include "model/muscles_equilibrium.hpp"
#include "model/rigid_restraints.hpp"
#include "util/errors.hpp"
#include "util/number_format.hpp"

namespace myofem::model {

namespace {

bool any_fibers(const Model& model) {
  for (const Model& m : model.muscles)
    if (m.fibers) return true;
  return false;
}

/// What was linearised, for the listing's header.
std::string linearisation_summary(const Model& model, const ModesQuery& query, double activation) {
  std::string what = std::to_string(model.muscles.size()) + " muscles (" ;
  for (std::size_t i = 0; i < model.muscle_names.size(); ++i) what += (i ? ", " : "") + model.muscle_names[i];
  what += "): ";
  if (query.elastic_only) return what + "their elastic bodies alone (no fibers, tendons, contact, joint, loads)";
  what += query.time ? "the system `simulate` integrates, about its state at t = " + format_number(*query.time) + " s"
                     : "the system `simulate` integrates, about the static equilibrium";
  if (query.activation) what += ", fibers at activation " + format_number(activation);
  int tendons = 0;
  for (const Model& m : model.muscles) tendons += m.tendons.num_tendons();
  if (tendons > 0) what += ", " + std::to_string(tendons) + " tendons";
  if (model.muscle_contact) what += ", contact between the muscles";
  if (model.joint)
    what += model.joint->dynamic ? ", with the [joint]'s body on its hinge (its angle one more DOF)"
                                 : " (the kinematic [joint] only follows a muscle: left out)";
  return what;
}

/// The systems of the elastic bodies alone (no fibers, tendons, contact or joint).
MultiMuscleSystem elastic_bodies(const Model& model) {
  std::vector<MuscleSystem> systems;
  for (const Model& m : model.muscles)
    systems.emplace_back(*m.body, *m.operators, std::nullopt, muscle::TendonSet(),
                         muscle::Activation(muscle::PiecewiseLinear::constant(0.0)));
  return MultiMuscleSystem(std::move(systems), nullptr, std::nullopt);
}

/// The rigid motions nothing holds, muscle by muscle: how many, and in words.
void count_free_motions(const Model& model, bool elastic_only, ModelModes& result) {
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    std::vector<int> held;  // its tendons to the joint's body, which the hinge holds
    if (!elastic_only && model.joint && model.joint->dynamic)
      for (const MuscleInsertion& insertion : model.joint->insertions)
        if (insertion.muscle == static_cast<int>(i))
          for (std::size_t k = 0; k < insertion.nodes.size(); ++k)
            if (insertion.max_forces[k] > 0.0) held.push_back(insertion.nodes[k]);
    const auto free = free_rigid_motions(model.muscles[i], elastic_only, held);
    if (free.empty()) continue;
    for (const auto& motions : free) result.num_rigid += motions.count();
    std::string phrase = free_motions_phrase(model.muscles[i], free);
    if (!elastic_only && model.muscle_contact) phrase += " (but the other muscles, where they press on it)";
    result.free_motions += (result.free_motions.empty() ? "" : "; ") + ("'" + model.muscle_names[i] + "': ") + phrase;
  }
}

/// Muscle i's kinetic energy matrix over the columns of `shapes`: Phi_i^T M_i Phi_i.
Eigen::MatrixXd muscle_energy(const MultiMuscleSystem& system, int i, const Eigen::MatrixXd& shapes) {
  const Eigen::MatrixXd part = shapes.middleRows(system.dof_offset(i), system.muscle(i).size());
  return part.transpose() * (system.muscle(i).mass() * part);
}

/// Modes of one frequency (uncoupled identical muscles, a symmetric
/// muscle's equal bendings) span a space in which the solver's basis is
/// arbitrary: it is turned, within the space (still M-orthonormal modes of
/// that frequency), to the one that separates the muscles where they are
/// separate, so that each such mode lies in one muscle.
void separate_equal_modes(const MultiMuscleSystem& system, solve::LinearisedModes& modes) {
  const Eigen::VectorXd& omega2 = modes.undamped_omega2;
  Eigen::MatrixXd& shapes = modes.shapes;
  for (Eigen::Index first = 0; first < shapes.cols();) {
    Eigen::Index end = first + 1;
    while (end < shapes.cols() &&
           std::abs(omega2[end] - omega2[first]) <= 1e-9 * modes.omega2_scale + 1e-10 * std::abs(omega2[first]))
      ++end;
    if (end - first > 1) {
      const Eigen::MatrixXd cluster = shapes.middleCols(first, end - first);
      Eigen::MatrixXd weighted = Eigen::MatrixXd::Zero(cluster.cols(), cluster.cols());
      for (int i = 0; i < system.num_muscles(); ++i) weighted += (i + 1.0) * muscle_energy(system, i, cluster);
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> turn(weighted);
      shapes.middleCols(first, end - first) = cluster * turn.eigenvectors();
    }
    first = end;
  }
}

/// Each mode's muscle of the largest kinetic energy share, and the share.
void assign_modes(const Model& model, const MultiMuscleSystem& system, ModelModes& result) {
  separate_equal_modes(system, result.modes);
  const Eigen::MatrixXd& shapes = result.modes.shapes;
  for (Eigen::Index k = 0; k < shapes.cols(); ++k) {
    const Eigen::VectorXd phi = shapes.col(k);
    double total = 0.0, best = -1.0;
    int best_muscle = 0;
    for (int i = 0; i < system.num_muscles(); ++i) {
      const Eigen::VectorXd part = system.part(i, phi);
      const double energy = part.dot(system.muscle(i).mass() * part);
      total += energy;
      if (energy > best) best = energy, best_muscle = i;
    }
    if (system.joint()) total += system.joint()->body.inertia * phi[system.joint_dof()] * phi[system.joint_dof()];
    result.mode_muscle.push_back(model.muscle_names[static_cast<std::size_t>(best_muscle)]);
    result.mode_muscle_share.push_back(total > 0.0 ? best / total : 0.0);
  }
}

}  // namespace

ModelModes muscles_modes(const scene::Scene& scene, const Model& model, const ModesQuery& query) {
  ModelModes result;
  // the statics' system holds each muscle's fibers at its activation at t = 0 (or --activation)
  std::vector<ElasticOperators> scaled;  // it refers to them
  const MultiMuscleSystem system = query.elastic_only ? elastic_bodies(model)
                                   : query.time       ? model.muscles_system()
                                                      : model.muscles_system_at_rest(1.0, scaled, query.activation);
  result.num_dofs = system.size();
  check_modes_query(scene.file, any_fibers(model), query, result.num_dofs);
  result.activation = query.activation ? *query.activation : 0.0;
  result.linearised = linearisation_summary(model, query, result.activation);
  count_free_motions(model, query.elastic_only, result);

  double time = 0.0;
  Eigen::VectorXd displacement = Eigen::VectorXd::Zero(system.size()), velocity = Eigen::VectorXd::Zero(system.size());
  if (query.time) {
    const Dynamics dynamics(model);  // with [reduction], the reduced model's state there, as for one muscle
    dynamics.integrate(scene.simulation.integrator, *query.time, *query.time,
                       [&](double t, const Eigen::VectorXd& state, const Eigen::VectorXd& rate) {
                         time = t;
                         displacement = state;
                         velocity = rate;
                       });
  } else if (!query.elastic_only) {
    if (!result.free_motions.empty()) {
      result.at_rest_because = result.free_motions;  // no equilibrium to find
    } else {
      try {
        displacement = muscles_static_equilibrium(model, query.activation);
      } catch (const SolverError& e) {
        result.at_rest_because = e.what();
      }
    }
  }
  result.modes = solve::linearised_modes(system, time, displacement, velocity, query.count, query.damped);
  result.num_zero = solve::zero_rigid_modes(result.modes, result.num_rigid);
  assign_modes(model, system, result);
  return result;
}

}  // namespace myofem::model
