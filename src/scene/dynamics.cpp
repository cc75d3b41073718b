#include "scene/dynamics.hpp"

#include "rigid/hinge_inverse_kinematics.hpp"

namespace myofem::scene {

Dynamics::Dynamics(const Model& model)
    : m_model(model), m_muscle(std::make_unique<solve::MuscleSystem>(model.system())) {
  if (model.joint && model.joint->dynamic)
    m_jointed = std::make_unique<solve::JointedMuscleSystem>(model.system(), model.joint->body, model.joint->tendons,
                                                             model.joint->gravity, model.joint->initial_angle);
}

const solve::SecondOrderSystem& Dynamics::system() const {
  if (m_jointed) return *m_jointed;
  return *m_muscle;
}

Eigen::Vector3d Dynamics::muscle_end(const Eigen::VectorXd& state) const {
  const Eigen::VectorXd x = m_muscle->positions(muscle_part(state));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int node : m_model.joint->nodes) mean += x.segment<3>(3 * node);
  return mean / static_cast<double>(m_model.joint->nodes.size());
}

double Dynamics::joint_angle(const Eigen::VectorXd& state) const {
  if (m_jointed) return m_jointed->angle(state);
  const auto& body = m_model.joint->body;
  return rigid::follow_target(body.joint, body.insertion, muscle_end(state)).angle;
}

Eigen::Isometry3d Dynamics::joint_transform(const Eigen::VectorXd& state) const {
  return m_model.joint->body.joint.transform(joint_angle(state));
}

double Dynamics::insertion_gap(const Eigen::VectorXd& state) const {
  const auto& body = m_model.joint->body;
  return (body.joint.point(body.insertion, joint_angle(state)) - muscle_end(state)).norm();
}

Eigen::VectorXd Dynamics::applied_forces(double time, const Eigen::VectorXd& state,
                                         const Eigen::VectorXd& velocity) const {
  if (m_jointed) return m_jointed->applied_forces(time, state, velocity);
  return m_muscle->applied_forces(time, state, velocity);
}

solve::IntegratorStats Dynamics::integrate(const solve::IntegratorOptions& options, double duration, double interval,
                                           const solve::OutputCallback& output, double until) const {
  return solve::integrate_trajectory(system(), solve::loading_kinks(*m_muscle, duration), options, duration, interval,
                                     output, until);
}

}  // namespace myofem::scene
