#include "model/simulation_probe.hpp"

#include <algorithm>

namespace myofem::model {

SimulationProbe::SimulationProbe(const Model& model, const Dynamics& dynamics, std::vector<int> node_set)
    : m_model(model), m_dynamics(dynamics), m_node_set(std::move(node_set)) {}

Eigen::VectorXd SimulationProbe::nodal_displacement(const Eigen::VectorXd& state) const {
  return m_dynamics.muscle().full(m_dynamics.muscle_part(state));
}

ProbeReading SimulationProbe::read(double time, const Eigen::VectorXd& state, const Eigen::VectorXd& rate) const {
  const MuscleSystem& system = m_dynamics.muscle();
  const Eigen::VectorXd u = m_dynamics.muscle_part(state);
  ProbeReading reading;
  reading.time = time;
  reading.muscle_force = m_model.measured_tendon >= 0 ? system.muscle_force(m_model.measured_tendon, time, u, m_dynamics.muscle_part(rate))
                                                    : 0.0;
  reading.activation = system.activation()(time);
  if (reads_joint_angle()) reading.joint_angle = m_dynamics.joint_angle(state);
  if (reads_node_set()) {
    const Eigen::VectorXd full = system.full(u);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int n : m_node_set) mean += full.segment<3>(3 * n);
    mean /= static_cast<double>(m_node_set.size());
    reading.node_set_displacement = mean;
  }
  if (reads_penetration()) {
    double deepest = 0.0;
    for (const auto& p : m_model.contact->penetrations(system.positions(u)))
      deepest = std::max({deepest, p.nodes, p.vertices});
    reading.penetration = deepest;
  }
  return reading;
}

}  // namespace myofem::model
