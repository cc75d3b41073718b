#include "model/jointed_muscle_system.hpp"

#include <array>
#include <stdexcept>

#include "muscle/tendon.hpp"
#include "muscle/zajac_curves.hpp"

namespace myofem::model {

namespace {

constexpr double min_length = 1e-12;  // cm

}  // namespace

JointedMuscleSystem::JointedMuscleSystem(MuscleSystem muscle, rigid::HingedBody body, InsertionTendons tendons,
                                         const Eigen::Vector3d& gravity, double initial_angle)
    : m_muscle(std::move(muscle)),
      m_body(std::move(body)),
      m_tendons(std::move(tendons)),
      m_gravity(gravity),
      m_initial_angle(initial_angle),
      m_num_muscle(m_muscle.size()) {
  if (!(m_body.inertia > 0.0)) throw std::invalid_argument("JointedMuscleSystem: the body's inertia must be > 0");
  const auto& dofs = m_muscle.body().dofs();
  for (int node : m_tendons.nodes)
    m_tendon_dofs.push_back({dofs.free_index(3 * node), dofs.free_index(3 * node + 1), dofs.free_index(3 * node + 2)});

  // M with the inertia appended, and explicit zeros where the tendons couple
  const int n = m_num_muscle;
  const solve::SparseMatrix& muscle_mass = m_muscle.mass();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(muscle_mass.nonZeros() + 6 * m_tendon_dofs.size() + 1);
  for (int col = 0; col < muscle_mass.outerSize(); ++col)
    for (solve::SparseMatrix::InnerIterator it(muscle_mass, col); it; ++it) entries.emplace_back(it.row(), col, it.value());
  for (const auto& node_dofs : m_tendon_dofs)
    for (int dof : node_dofs)
      if (dof >= 0) {
        entries.emplace_back(dof, n, 0.0);
        entries.emplace_back(n, dof, 0.0);
      }
  entries.emplace_back(n, n, m_body.inertia);
  m_mass.resize(n + 1, n + 1);
  m_mass.setFromTriplets(entries.begin(), entries.end());
  m_mass.makeCompressed();
  m_muscle_stiffness = muscle_mass;
  m_muscle_damping = muscle_mass;
}

Eigen::VectorXd JointedMuscleSystem::node_positions(const Eigen::VectorXd& displacement) const {
  return m_muscle.positions(displacement.head(m_num_muscle));
}

JointedMuscleSystem::TendonState JointedMuscleSystem::tendon_state(int i, const Eigen::Vector3d& node,
                                                                   const Eigen::Vector3d& insertion,
                                                                   const double* rate) const {
  TendonState s;
  const Eigen::Vector3d r = insertion - node;
  const double length = r.norm();
  if (length < min_length) return {Eigen::Vector3d::Zero(), 0.0, Eigen::Matrix3d::Zero(), 0.0};
  s.direction = r / length;
  const auto index = static_cast<std::size_t>(i);
  const double rest = m_tendons.rest_lengths[index];
  const muscle::CurveValue f = muscle::tendon_force_strain((length - rest) / rest);
  s.tension = m_tendons.max_forces[index] * f.value;
  double slope = m_tendons.max_forces[index] * f.slope / rest;
  if (rate && index < m_tendons.node_masses.size()) {
    const muscle::ViscoelasticTension t =
        muscle::viscoelastic_tension(s.tension, slope, 0.0, *rate, m_tendons.damping_ratio, m_tendons.node_masses[index]);
    s.tension = t.tension;
    slope = t.stiffness;
    s.damping = t.damping;
  }
  const Eigen::Matrix3d outer = s.direction * s.direction.transpose();
  s.hessian = slope * outer + (s.tension / length) * (Eigen::Matrix3d::Identity() - outer);
  return s;
}

double JointedMuscleSystem::tendon_rate(int i, const Eigen::Vector3d& direction, const Eigen::VectorXd& velocity,
                                        const Eigen::Vector3d& point_rate) const {
  const auto index = static_cast<std::size_t>(i);
  Eigen::Vector3d node_velocity = Eigen::Vector3d::Zero();
  for (int d = 0; d < 3; ++d)
    if (m_tendon_dofs[index][d] >= 0) node_velocity[d] = velocity[m_tendon_dofs[index][d]];
  return direction.dot(point_rate * velocity[m_num_muscle] - node_velocity);
}

Eigen::Matrix4d JointedMuscleSystem::tendon_tangent(const TendonState& s, const Eigen::Vector3d& rate,
                                                    const Eigen::Vector3d& curvature) const {
  Eigen::Matrix4d k;
  const Eigen::Vector3d coupling = -s.hessian * rate;
  k.topLeftCorner<3, 3>() = s.hessian;
  k.topRightCorner<3, 1>() = coupling;
  k.bottomLeftCorner<1, 3>() = coupling.transpose();
  k(3, 3) = rate.dot(s.hessian * rate) + s.tension * s.direction.dot(curvature);
  return k;
}

void JointedMuscleSystem::embed_muscle_matrix(const solve::SparseMatrix& muscle, solve::SparseMatrix& target) const {
  // column c < n of the augmented pattern is column c of the muscle's plus,
  // possibly, row n at its end (the largest row): copy by offset
  target = m_mass;
  double* values = target.valuePtr();
  for (int k = 0; k < target.nonZeros(); ++k) values[k] = 0.0;
  const int* outer = target.outerIndexPtr();
  const int* muscle_outer = muscle.outerIndexPtr();
  for (int col = 0; col < m_num_muscle; ++col)
    for (int k = muscle_outer[col]; k < muscle_outer[col + 1]; ++k)
      values[outer[col] + (k - muscle_outer[col])] = muscle.valuePtr()[k];
}

void JointedMuscleSystem::add_tendon_tangents(const Eigen::VectorXd& x, double angle, const Eigen::VectorXd& velocity,
                                              solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const {
  const int n = m_num_muscle;
  const Eigen::Vector3d insertion = m_body.joint.point(m_body.insertion, angle);
  const Eigen::Vector3d rate = m_body.joint.point_rate(m_body.insertion, angle);
  const Eigen::Vector3d curvature = m_body.joint.point_curvature(m_body.insertion, angle);
  for (std::size_t i = 0; i < m_tendons.nodes.size(); ++i) {
    const Eigen::Vector3d node = x.segment<3>(3 * m_tendons.nodes[i]);
    const TendonState elastic = tendon_state(static_cast<int>(i), node, insertion);
    const double length_rate = tendon_rate(static_cast<int>(i), elastic.direction, velocity, rate);
    const TendonState s = tendon_state(static_cast<int>(i), node, insertion, &length_rate);
    const Eigen::Matrix4d k = tendon_tangent(s, rate, curvature);
    // dl/dt = g . (v_node, theta') with g = (-e, e . p'): D = (dT/dl') g g^T
    Eigen::Vector4d g;
    g << -s.direction, s.direction.dot(rate);
    const Eigen::Matrix4d c = s.damping * g * g.transpose();
    std::array<int, 4> index{m_tendon_dofs[i][0], m_tendon_dofs[i][1], m_tendon_dofs[i][2], n};
    for (int col = 0; col < 4; ++col) {
      if (index[col] < 0) continue;
      for (int row = 0; row < 4; ++row)
        if (index[row] >= 0) {
          stiffness.coeffRef(index[row], index[col]) += k(row, col);
          if (s.damping > 0.0) damping.coeffRef(index[row], index[col]) += c(row, col);
        }
    }
  }
}

void JointedMuscleSystem::force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                Eigen::VectorXd& force) const {
  const int n = m_num_muscle;
  m_head = displacement.head(n);
  m_head_velocity = velocity.head(n);
  m_head_force.resize(n);
  m_muscle.force(time, m_head, m_head_velocity, m_head_force);
  force.head(n) = m_head_force;

  const double angle = this->angle(displacement), rate = velocity[n];
  double joint_force = m_body.generalized_force(angle, rate, m_gravity);
  const Eigen::VectorXd x = m_muscle.positions(m_head);
  const Eigen::Vector3d insertion = m_body.joint.point(m_body.insertion, angle);
  const Eigen::Vector3d point_rate = m_body.joint.point_rate(m_body.insertion, angle);
  for (std::size_t i = 0; i < m_tendons.nodes.size(); ++i) {
    // the tendon's own damping (Kelvin-Voigt), not the tissue's beta
    const Eigen::Vector3d node = x.segment<3>(3 * m_tendons.nodes[i]);
    const TendonState elastic = tendon_state(static_cast<int>(i), node, insertion);
    const double length_rate = tendon_rate(static_cast<int>(i), elastic.direction, velocity, point_rate);
    const TendonState s = tendon_state(static_cast<int>(i), node, insertion, &length_rate);
    // T e on the node, -T e . p' on the joint
    Eigen::Vector4d pull;
    pull << s.tension * s.direction, -s.tension * s.direction.dot(point_rate);
    for (int d = 0; d < 3; ++d)
      if (m_tendon_dofs[i][d] >= 0) force[m_tendon_dofs[i][d]] += pull[d];
    joint_force += pull[3];
  }
  force[n] = joint_force;
}

void JointedMuscleSystem::tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                   solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const {
  const int n = m_num_muscle;
  m_head = displacement.head(n);
  m_head_velocity = velocity.head(n);
  m_muscle.tangents(time, m_head, m_head_velocity, m_muscle_stiffness, m_muscle_damping);
  embed_muscle_matrix(m_muscle_stiffness, stiffness);
  embed_muscle_matrix(m_muscle_damping, damping);
  const double angle = this->angle(displacement);
  stiffness.coeffRef(n, n) += m_body.stiffness(angle, m_gravity);
  damping.coeffRef(n, n) += m_body.damping_coefficient();
  const Eigen::VectorXd x = m_muscle.positions(m_head);
  add_tendon_tangents(x, angle, velocity, stiffness, damping);
}

double JointedMuscleSystem::insertion_force(const Eigen::VectorXd& displacement) const {
  const double angle = this->angle(displacement);
  const Eigen::VectorXd x = node_positions(displacement);
  const Eigen::Vector3d insertion = m_body.joint.point(m_body.insertion, angle);
  double total = 0.0;
  for (std::size_t i = 0; i < m_tendons.nodes.size(); ++i)
    total += tendon_state(static_cast<int>(i), x.segment<3>(3 * m_tendons.nodes[i]), insertion).tension;
  return total;
}

Eigen::VectorXd JointedMuscleSystem::applied_forces(double time, const Eigen::VectorXd& displacement,
                                                    const Eigen::VectorXd& velocity) const {
  const int n = m_num_muscle;
  Eigen::VectorXd forces = m_muscle.applied_forces(time, displacement.head(n), velocity.head(n));
  const double angle = this->angle(displacement);
  const Eigen::VectorXd x = node_positions(displacement);
  const Eigen::Vector3d insertion = m_body.joint.point(m_body.insertion, angle);
  const Eigen::Vector3d point_rate = m_body.joint.point_rate(m_body.insertion, angle);
  for (std::size_t i = 0; i < m_tendons.nodes.size(); ++i) {
    const int node = m_tendons.nodes[i];
    const TendonState elastic = tendon_state(static_cast<int>(i), x.segment<3>(3 * node), insertion);
    const double length_rate = tendon_rate(static_cast<int>(i), elastic.direction, velocity, point_rate);
    const TendonState s = tendon_state(static_cast<int>(i), x.segment<3>(3 * node), insertion, &length_rate);
    forces.segment<3>(3 * node) += s.tension * s.direction;
  }
  return forces;
}

}  // namespace myofem::model
