#pragma once
/// @file simulation_probe.hpp
/// What `simulate` reads off the state at each output: the muscle force on
/// the measured tendon group, the activation, the joint's angle, the mean
/// displacement of a node set and the deepest penetration into a collider.

#include <Eigen/Core>

#include <optional>
#include <vector>

#include "model/dynamics.hpp"
#include "model/model.hpp"

namespace myofem::model {

struct ProbeReading {
  double time = 0.0;          ///< s
  double muscle_force = 0.0;  ///< on the measured tendon group, dyne (0 without tendons)
  double activation = 0.0;    ///< a(t)
  std::optional<double> joint_angle;                  ///< rad, with a [joint]
  std::optional<Eigen::Vector3d> node_set_displacement;  ///< mean over the node set, cm, with one
  std::optional<double> penetration;  ///< deepest of any node or embedded vertex into any collider, cm, with colliders
};

class SimulationProbe {
 public:
  /// Keeps references to model and dynamics (they must outlive it).
  /// @param[in] node_set node indices whose mean displacement is read; empty for none
  SimulationProbe(const Model& model, const Dynamics& dynamics, std::vector<int> node_set = {});

  bool reads_joint_angle() const { return m_dynamics.has_joint(); }
  bool reads_node_set() const { return !m_node_set.empty(); }
  bool reads_penetration() const { return m_model.contact != nullptr; }

  /// The reading at a system state (Dynamics' state: the muscle's free DOFs, a dynamic joint's angle).
  /// `rate`: the state's time derivative (the measured tendon's damping reads its velocity)
  ProbeReading read(double time, const Eigen::VectorXd& state, const Eigen::VectorXd& rate) const;
  /// Every node's displacement at a state, full 3n, cm (zero at fixed DOFs).
  Eigen::VectorXd nodal_displacement(const Eigen::VectorXd& state) const;

 private:
  const Model& m_model;
  const Dynamics& m_dynamics;
  std::vector<int> m_node_set;
};

}  // namespace myofem::model
