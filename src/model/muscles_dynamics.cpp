#include "model/muscles_dynamics.hpp"

#include <algorithm>

#include "fem/boundary_faces.hpp"
#include "model/muscle_trajectory.hpp"

namespace myofem::model {

namespace {

/// The muscles' boundaries, to measure how deep one is inside another where
/// no [muscle_contact] keeps them out (its law unused).
std::shared_ptr<const contact::MuscleContact> overlap_measure(const Model& model) {
  if (model.muscle_contact) return model.muscle_contact;
  std::vector<contact::ContactBody> bodies;
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    const fem::Mesh& mesh = model.muscles[i].body->mesh();
    contact::ContactBody body;
    body.name = model.muscle_names[i];
    body.first_node = model.muscle_first_nodes[i];
    body.rest_positions = Eigen::Map<const Eigen::VectorXd>(mesh.nodes.data(), mesh.num_dofs());
    body.faces = fem::boundary_faces(mesh);
    bodies.push_back(std::move(body));
  }
  return std::make_shared<const contact::MuscleContact>(std::move(bodies), contact::PenaltyLaw{1.0, 0.0});
}

}  // namespace

MusclesDynamics::MusclesDynamics(const Model& model)
    : m_model(model), m_system(model.muscles_system()), m_split(m_system), m_overlap(overlap_measure(model)) {}

Eigen::VectorXd MusclesDynamics::full(const Eigen::VectorXd& state) const {
  Eigen::VectorXd out(3 * m_system.num_nodes());
  for (int i = 0; i < num_muscles(); ++i) {
    const Eigen::VectorXd part = m_system.muscle(i).full(m_system.part(i, state));
    out.segment(3 * m_system.node_offset(i), part.size()) = part;
  }
  return out;
}

bool MusclesDynamics::measures(int i) const {
  if (m_model.muscles[i].measured_tendon >= 0) return true;
  if (!m_system.joint()) return false;
  for (const MuscleInsertion& insertion : m_system.joint()->insertions)
    if (insertion.muscle == i) return true;
  return false;
}

double MusclesDynamics::measured_force(int i, double time, const Eigen::VectorXd& state,
                                       const Eigen::VectorXd& velocity) const {
  const int group = m_model.muscles[i].measured_tendon;
  if (group >= 0)
    return m_system.muscle(i).muscle_force(group, time, m_system.part(i, state), m_system.part(i, velocity));
  return m_system.insertion_force(i, state);
}

double MusclesDynamics::activation(int i, double time) const {
  return m_model.muscles[i].fibers ? m_system.muscle(i).activation()(time) : 0.0;
}

double MusclesDynamics::penetration(const Eigen::VectorXd& state) const {
  return m_overlap->deepest_penetration(m_system.positions(state));
}

TrajectorySample MusclesDynamics::sample(double time, const Eigen::VectorXd& state, const Eigen::VectorXd& velocity) const {
  TrajectorySample s;
  s.time = time;
  s.displacement = full(state);
  s.velocity = full(velocity);
  s.force = m_system.applied_forces(time, state, velocity);
  std::vector<Eigen::VectorXd> tensions;
  Eigen::Index count = 0;
  bool have_activation = false;
  for (int i = 0; i < num_muscles(); ++i) {
    const TrajectorySample own =
        sample_state(m_system.muscle(i), time, m_system.part(i, state), m_system.part(i, velocity));
    if (!have_activation && m_model.muscles[i].fibers) {
      s.activation = own.activation;
      have_activation = true;
    }
    count += own.fiber_force.size();
    tensions.push_back(own.fiber_force);
  }
  s.fiber_force.resize(count);
  count = 0;
  for (const Eigen::VectorXd& t : tensions) {
    s.fiber_force.segment(count, t.size()) = t;
    count += t.size();
  }
  if (has_joint()) {
    s.joint_angle = m_system.angle(state);
    s.joint_rate = velocity[m_system.joint_dof()];
  }
  return s;
}

solve::IntegratorStats MusclesDynamics::integrate(const solve::IntegratorOptions& options, double duration,
                                                  double interval, const solve::OutputCallback& output,
                                                  double until) const {
  return solve::integrate_trajectory(m_system, muscles_loading_kinks(m_system, duration), options, duration, interval,
                                     output, until);
}

std::vector<double> muscles_loading_kinks(const MultiMuscleSystem& system, double duration) {
  std::vector<double> kinks;
  for (int i = 0; i < system.num_muscles(); ++i) {
    const std::vector<double> own = loading_kinks(system.muscle(i), duration);
    kinks.insert(kinks.end(), own.begin(), own.end());
  }
  std::sort(kinks.begin(), kinks.end());
  kinks.erase(std::unique(kinks.begin(), kinks.end()), kinks.end());
  return kinks;
}

int num_fibers(const Model& model) {
  if (!model.has_muscles()) return model.fibers ? model.fibers->num_fibers() : 0;
  int count = 0;
  for (const Model& m : model.muscles) count += num_fibers(m);
  return count;
}

}  // namespace myofem::model
