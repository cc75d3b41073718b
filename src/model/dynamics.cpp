#include "model/dynamics.hpp"

#include <chrono>

#include "model/muscle_trajectory.hpp"
#include "model/muscles_reduction.hpp"
#include "rigid/hinge_inverse_kinematics.hpp"

namespace myofem::model {

rigid::HingeJoint hinge_joint(const scene::JointSpec& spec) {
  return {spec.hinge, spec.axis, spec.rest_angle, spec.min_angle, spec.max_angle};
}

double follow_angle(const scene::JointSpec& spec, const Eigen::MatrixXd& rest_nodes, const Eigen::VectorXd& displacement) {
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  for (int node : spec.nodes) end += rest_nodes.row(node).transpose() + displacement.segment<3>(3 * node);
  end /= static_cast<double>(spec.nodes.size());
  return rigid::follow_target(hinge_joint(spec), spec.insertion, end).angle;
}

Dynamics::Dynamics(const Model& model) : m_model(model) {
  if (model.has_muscles()) {
    m_muscles = std::make_unique<MusclesDynamics>(model);
    // the muscles' linear parts are projected once; the contact and the joint between them are in the remainder
    if (model.reduction)
      m_reduced = std::make_unique<ReducedModel>(MusclesReduction(model, m_muscles->system(), m_muscles->split()),
                                                 system(), &m_muscles->split());
    return;
  }
  m_muscle = std::make_unique<MuscleSystem>(model.system());
  if (model.joint && model.joint->dynamic)
    m_jointed = std::make_unique<JointedMuscleSystem>(model.jointed(model.system()));
  // the muscle alone splits off its linear part; a jointed system is projected whole
  if (model.reduction)
    m_reduced = std::make_unique<ReducedModel>(model, system(), m_jointed ? nullptr : m_muscle.get());
}

Dynamics::~Dynamics() = default;

const solve::SecondOrderSystem& Dynamics::system() const {
  if (m_muscles) return m_muscles->system();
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
  if (m_muscles) return m_muscles->joint_angle(state);
  if (m_jointed) return m_jointed->angle(state);
  return follow_angle(*m_model.joint_spec, m_muscle->body().mesh().nodes, m_muscle->full(muscle_part(state)));
}

TrajectorySample Dynamics::sample(double time, const Eigen::VectorXd& state,
                                         const Eigen::VectorXd& velocity) const {
  if (m_muscles) return m_muscles->sample(time, state, velocity);
  TrajectorySample s = sample_state(*m_muscle, time, muscle_part(state), muscle_part(velocity));
  if (m_jointed) {
    s.force = m_jointed->applied_forces(time, state, velocity);
    s.joint_angle = m_jointed->angle(state);
    s.joint_rate = velocity[m_jointed->num_muscle_dofs()];
  }
  return s;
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
  if (m_muscles) return m_muscles->system().applied_forces(time, state, velocity);
  if (m_jointed) return m_jointed->applied_forces(time, state, velocity);
  return m_muscle->applied_forces(time, state, velocity);
}

solve::IntegratorStats Dynamics::integrate(const solve::IntegratorOptions& options, double duration, double interval,
                                           const solve::OutputCallback& output, double until) const {
  if (m_muscles && !m_reduced) return m_muscles->integrate(options, duration, interval, output, until);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<double> kinks =
      m_muscles ? muscles_loading_kinks(m_muscles->system(), duration) : loading_kinks(*m_muscle, duration);
  solve::IntegratorStats stats;
  if (m_reduced) {
    using Solver = solve::IntegratorOptions::LinearSolver;
    solve::IntegratorOptions reduced_options = options;
    // the reduced Newton system r x r, densely; "dense": CVODE's own dense LU on the 2r state, exact Jacobian
    reduced_options.linear_solver = options.linear_solver == Solver::dense ? Solver::dense_tangents : Solver::dense_reduced;
    reduced_options.atol_scale = m_reduced->atol_scale();
    reduced_options.own_vector_kernels = true;  // the library's unoptimised kernels were a third of its small steps
    const solve::ProjectedSystem& reduced = m_reduced->system();
    Eigen::VectorXd u, v;
    stats = solve::integrate_trajectory(
        reduced, kinks, reduced_options, duration, interval,
        [&](double t, const Eigen::VectorXd& coordinates, const Eigen::VectorXd& rates) {
          u.noalias() = reduced.basis() * coordinates;
          v.noalias() = reduced.basis() * rates;
          output(t, u, v);
        },
        until);
  } else {
    stats = solve::integrate_trajectory(system(), kinks, options, duration, interval, output, until);
  }
  m_integration_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace myofem::model
