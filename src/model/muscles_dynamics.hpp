#pragma once
/// @file muscles_dynamics.hpp
/// What the integrators run for a scene of several muscles
/// (model::Model::has_muscles()): MultiMuscleSystem, and how its state reads
/// on the scene's mesh, the union of the muscles' meshes (muscle i's nodes
/// from its first_node), as Dynamics reads one muscle's.

#include <Eigen/Core>

#include <string>
#include <vector>

#include "model/model.hpp"
#include "model/multi_muscle_split.hpp"
#include "model/multi_muscle_system.hpp"
#include "model/trajectory_sample.hpp"
#include "solve/cvode_integrator.hpp"
#include "solve/trajectory.hpp"

namespace myofem::model {

class MusclesDynamics {
 public:
  /// Keeps a reference to the model (it must outlive this); requires model.has_muscles().
  explicit MusclesDynamics(const Model& model);

  const MultiMuscleSystem& system() const { return m_system; }
  /// Its linear part and the rest (what the reduced model projects).
  const MultiMuscleSplit& split() const { return m_split; }
  int num_muscles() const { return m_system.num_muscles(); }
  bool has_joint() const { return m_system.joint().has_value(); }

  /// Every node's displacement (or velocity) of the scene's mesh, 3 #nodes, from a state.
  Eigen::VectorXd full(const Eigen::VectorXd& state) const;
  /// The joint angle of a state, rad (requires has_joint()).
  double joint_angle(const Eigen::VectorXd& state) const { return m_system.angle(state); }
  /// Whether muscle i has a force to report: a measured [[tendon]] group, or tendons to the joint.
  bool measures(int i) const;
  /// Muscle i's force, dyne: its measured tendon group's reaction, or
  /// without one the summed tension of its tendons to the joint (0 without either).
  /// The state's rate enters through the tendons' own damping.
  double measured_force(int i, double time, const Eigen::VectorXd& state, const Eigen::VectorXd& velocity) const;
  /// Muscle i's activation a(t) (0 without fibers).
  double activation(int i, double time) const;
  /// The deepest point of any muscle inside another, cm: by [muscle_contact]'s
  /// points (boundary nodes, embedded surfaces' vertices); without it, of the
  /// boundary nodes, measured only (nothing keeps them out).
  double penetration(const Eigen::VectorXd& state) const;

  /// The sample on the scene's mesh: displacements, velocities, applied
  /// forces (contact and insertion tendons too), every muscle's fiber
  /// tensions in the muscles' order, the first active muscle's activation,
  /// the joint's angle.
  TrajectorySample sample(double time, const Eigen::VectorXd& state, const Eigen::VectorXd& velocity) const;

  /// Integrates from rest, restarting at every muscle's loading kinks.
  solve::IntegratorStats integrate(const solve::IntegratorOptions& options, double duration, double interval,
                                   const solve::OutputCallback& output, double until = 1e300) const;

 private:
  const Model& m_model;
  MultiMuscleSystem m_system;
  MultiMuscleSplit m_split;
  /// What penetration() measures with: the system's contact, or one of the muscles' boundaries.
  std::shared_ptr<const contact::MuscleContact> m_overlap;
};

/// Every muscle's loading kinks up to `duration` (model/muscle_trajectory.hpp), merged, s.
std::vector<double> muscles_loading_kinks(const MultiMuscleSystem& system, double duration);

/// The total number of fibers of a model (one muscle's or all of several).
int num_fibers(const Model& model);

}  // namespace myofem::model
