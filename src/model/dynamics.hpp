#pragma once
/// @file dynamics.hpp
/// What the integrators run for a scene, and how its state reads: the muscle
/// alone, or the muscle with its jointed body (coupling = "dynamic", the joint
/// angle an extra state). With coupling = "kinematic" the muscle runs alone
/// and the joint angle follows its end by inverse kinematics at each output.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <vector>

#include "model/jointed_muscle_system.hpp"
#include "model/model.hpp"
#include "model/muscles_dynamics.hpp"
#include "model/reduced_model.hpp"
#include "model/trajectory_sample.hpp"
#include "solve/cvode_integrator.hpp"
#include "solve/trajectory.hpp"

namespace myofem::model {

/// The [joint]'s hinge: geometry and limits.
rigid::HingeJoint hinge_joint(const scene::JointSpec& spec);

/// A kinematic joint's angle, rad: the inverse kinematics' angle putting the
/// insertion nearest the mean of the joint's nodes at X + displacement.
/// @param[in] rest_nodes the mesh's nodes, #nodes x 3, cm
/// @param[in] displacement full 3n, cm
double follow_angle(const scene::JointSpec& spec, const Eigen::MatrixXd& rest_nodes, const Eigen::VectorXd& displacement);

class Dynamics {
 public:
  /// Keeps a reference to the model (it must outlive this). With
  /// [reduction] it builds the reduced model (its basis) here.
  explicit Dynamics(const Model& model);
  ~Dynamics();

  const solve::SecondOrderSystem& system() const;
  /// The one muscle's system (not for a scene of several: see muscles()).
  const MuscleSystem& muscle() const { return *m_muscle; }
  /// A scene of several muscles' dynamics (null for one muscle).
  const MusclesDynamics* muscles() const { return m_muscles.get(); }
  /// Null unless the joint is dynamic.
  const JointedMuscleSystem* jointed() const { return m_jointed.get(); }

  /// The muscle's free displacements (or velocities) out of a system state.
  Eigen::VectorXd muscle_part(const Eigen::VectorXd& state) const { return state.head(m_muscle->size()); }

  bool has_joint() const { return m_muscles ? m_muscles->has_joint() : m_model.joint.has_value(); }
  /// The joint angle of a state, rad: the state's (dynamic) or the inverse
  /// kinematics' (kinematic: the angle putting the insertion nearest the mean
  /// position of the joint's nodes). Requires has_joint().
  double joint_angle(const Eigen::VectorXd& state) const;
  /// The hinged body's rigid transform at a state. Requires has_joint().
  Eigen::Isometry3d joint_transform(const Eigen::VectorXd& state) const;
  /// Distance from the insertion to the muscle's end (mean of the joint's nodes), cm.
  double insertion_gap(const Eigen::VectorXd& state) const;

  /// Applied nodal forces (the muscle's, plus the insertion tendons' pull), full 3n, dyne.
  Eigen::VectorXd applied_forces(double time, const Eigen::VectorXd& state, const Eigen::VectorXd& velocity) const;

  /// The sample (all nodes) at a state: the muscle's, with the insertion
  /// tendons' pull in the forces and the joint's angle.
  TrajectorySample sample(double time, const Eigen::VectorXd& state, const Eigen::VectorXd& velocity) const;

  /// Integrates from rest, restarting at the loading's kinks (integrate_trajectory).
  /// With [reduction], the reduced model's 2r state (CVODE's dense solver,
  /// the tolerances' atol per coordinate), handing `output` the full state
  /// Phi q, Phi q' at each output time.
  solve::IntegratorStats integrate(const solve::IntegratorOptions& options, double duration, double interval,
                                   const solve::OutputCallback& output, double until = 1e300) const;

  /// Null without [reduction].
  const ReducedModel* reduced() const { return m_reduced.get(); }
  /// Wall time of the last integrate(), s.
  double integration_seconds() const { return m_integration_seconds; }

 private:
  Eigen::Vector3d muscle_end(const Eigen::VectorXd& state) const;

  const Model& m_model;
  std::unique_ptr<MuscleSystem> m_muscle;
  std::unique_ptr<JointedMuscleSystem> m_jointed;
  std::unique_ptr<MusclesDynamics> m_muscles;
  std::unique_ptr<ReducedModel> m_reduced;
  mutable double m_integration_seconds = 0.0;
};

}  // namespace myofem::model
