#include "model/multi_muscle_system.hpp"

#include <stdexcept>

#include "fem/nodal_block_writer.hpp"
#include "muscle/tendon_segment.hpp"
#include "util/profiler.hpp"

namespace myofem::model {

namespace {

solve::SparseMatrix inertia_block(const std::optional<SharedJoint>& joint) {
  solve::SparseMatrix block(1, 1);
  if (joint) {
    block.insert(0, 0) = joint->body.inertia;
    block.makeCompressed();
  }
  return block;
}

std::vector<const solve::SparseMatrix*> diagonal_blocks(const std::vector<MuscleSystem>& muscles,
                                                        const std::optional<SharedJoint>& joint,
                                                        const solve::SparseMatrix& joint_block) {
  std::vector<const solve::SparseMatrix*> blocks;
  for (const MuscleSystem& m : muscles) blocks.push_back(&m.mass());
  if (joint) blocks.push_back(&joint_block);
  return blocks;
}

/// The 4 x 4 Hessian of one insertion tendon's energy in (x_node, theta).
Eigen::Matrix4d insertion_tangent(const muscle::TendonSegment& s, const Eigen::Vector3d& rate,
                                  const Eigen::Vector3d& curvature) {
  Eigen::Matrix4d k;
  const Eigen::Vector3d coupling = -s.hessian * rate;
  k.topLeftCorner<3, 3>() = s.hessian;
  k.topRightCorner<3, 1>() = coupling;
  k.bottomLeftCorner<1, 3>() = coupling.transpose();
  k(3, 3) = rate.dot(s.hessian * rate) + s.tension * s.direction.dot(curvature);
  return k;
}

}  // namespace

MultiMuscleSystem::MultiMuscleSystem(std::vector<MuscleSystem> muscles,
                                     std::shared_ptr<const contact::MuscleContact> contact,
                                     std::optional<SharedJoint> joint, double pattern_slack)
    : m_muscles(std::move(muscles)),
      m_contact(std::move(contact)),
      m_joint(std::move(joint)),
      m_pattern_slack(pattern_slack),
      m_joint_block(inertia_block(m_joint)),
      m_layout(diagonal_blocks(m_muscles, m_joint, m_joint_block)) {
  if (m_muscles.empty()) throw std::invalid_argument("MultiMuscleSystem: no muscles");
  if (m_joint && !(m_joint->body.inertia > 0.0))
    throw std::invalid_argument("MultiMuscleSystem: the jointed body's inertia must be > 0");
  // the combined numbering: nodes muscle after muscle, the free DOFs likewise
  // (a DofMap numbers free DOFs in the order of the full ones, as the state does)
  m_node_offsets.push_back(0);
  std::vector<int> fixed;
  for (const MuscleSystem& m : m_muscles) {
    const fem::DofMap& dofs = m.body().dofs();
    for (int d = 0; d < dofs.num_full(); ++d)
      if (dofs.is_fixed(d)) fixed.push_back(3 * m_node_offsets.back() + d);
    m_node_offsets.push_back(m_node_offsets.back() + dofs.num_full() / 3);
  }
  m_dofs = std::make_unique<fem::DofMap>(m_node_offsets.back(), fixed);
  if (m_contact && m_contact->num_nodes() > num_nodes())
    throw std::invalid_argument("MultiMuscleSystem: the contact's bodies have more nodes than the muscles");

  // the insertion tendons couple their nodes' DOFs with the joint coordinate
  std::vector<std::pair<int, int>> couplings;
  if (m_joint) {
    const int q = joint_dof();
    for (const MuscleInsertion& insertion : m_joint->insertions) {
      std::vector<TendonDofs> dofs;
      for (int node : insertion.nodes) {
        TendonDofs t;
        for (int d = 0; d < 3; ++d) {
          t.dofs[d] = m_dofs->free_index(3 * (m_node_offsets[insertion.muscle] + node) + d);
          if (t.dofs[d] >= 0) couplings.emplace_back(t.dofs[d], q);
        }
        dofs.push_back(t);
      }
      m_tendon_dofs.push_back(std::move(dofs));
    }
  }
  m_layout.add_couplings(couplings);
  fill_mass();

  const int m = num_muscles();
  m_block_stiffness.resize(m);
  m_block_damping.resize(m);
  m_part_u.resize(m);
  m_part_v.resize(m);
  m_part_f.resize(m);
  m_contact_force.resize(3 * num_nodes());
}

void MultiMuscleSystem::fill_mass() const {
  m_mass = m_layout.pattern();
  for (int i = 0; i < num_muscles(); ++i) m_layout.assign_block(i, m_muscles[i].mass(), 1.0, m_mass);
  if (m_joint) m_layout.assign_block(num_muscles(), m_joint_block, 1.0, m_mass);
}

bool MultiMuscleSystem::symmetric_tangents() const {
  for (const MuscleSystem& m : m_muscles)
    if (!m.symmetric_tangents()) return false;
  return true;
}

double MultiMuscleSystem::angle(const Eigen::VectorXd& displacement) const {
  return m_joint->initial_angle + displacement[joint_dof()];
}

Eigen::VectorXd MultiMuscleSystem::positions(const Eigen::VectorXd& displacement) const {
  Eigen::VectorXd x(3 * num_nodes());
  for (int i = 0; i < num_muscles(); ++i)
    x.segment(3 * m_node_offsets[i], 3 * (m_node_offsets[i + 1] - m_node_offsets[i])) =
        m_muscles[i].positions(part(i, displacement));
  return x;
}

Eigen::VectorXd MultiMuscleSystem::nodal_velocities(const Eigen::VectorXd& velocity) const {
  return m_dofs->expand(velocity.head(m_dofs->num_free()));
}

void MultiMuscleSystem::force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                              Eigen::VectorXd& force) const {
  force.resize(size());
  for (int i = 0; i < num_muscles(); ++i) {
    m_part_u[i] = part(i, displacement);
    m_part_v[i] = part(i, velocity);
    m_part_f[i].resize(m_muscles[i].size());
    m_muscles[i].force(time, m_part_u[i], m_part_v[i], m_part_f[i]);
    force.segment(dof_offset(i), m_muscles[i].size()) = m_part_f[i];
  }
  add_coupling_forces(displacement, velocity, force);
}

void MultiMuscleSystem::add_coupling_forces(const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                            Eigen::VectorXd& force) const {
  if (!m_contact && !m_joint) return;
  const Eigen::VectorXd x = positions(displacement);
  if (m_contact) {
    MYOFEM_PROFILE_SCOPE("solve.force.muscle_contact");
    m_contact_force.setZero();
    m_contact->add_forces(x, nodal_velocities(velocity), m_contact_force);
    const auto& free_to_full = m_dofs->free_to_full();
    for (std::size_t k = 0; k < free_to_full.size(); ++k) force[static_cast<Eigen::Index>(k)] += m_contact_force[free_to_full[k]];
  }
  if (m_joint) add_joint_forces(x, displacement, velocity, force);
}

template <class Visit>
void MultiMuscleSystem::for_each_insertion_tendon(const Eigen::VectorXd& x, double angle, const Eigen::VectorXd& velocity,
                                                  Visit visit) const {
  const rigid::HingeJoint& hinge = m_joint->body.joint;
  const double angle_rate = velocity[joint_dof()];
  for (std::size_t j = 0; j < m_joint->insertions.size(); ++j) {
    const MuscleInsertion& insertion = m_joint->insertions[j];
    const Eigen::Vector3d p = hinge.point(insertion.insertion, angle);
    const Eigen::Vector3d p_rate = hinge.point_rate(insertion.insertion, angle);
    const Eigen::Vector3d p_curvature = hinge.point_curvature(insertion.insertion, angle);
    const bool damped = insertion.damping_ratio > 0.0 && insertion.node_masses.size() == insertion.nodes.size();
    for (std::size_t k = 0; k < insertion.nodes.size(); ++k) {
      const int node = m_node_offsets[insertion.muscle] + insertion.nodes[k];
      const TendonDofs& dofs = m_tendon_dofs[j][k];
      muscle::TendonSegment s =
          muscle::tendon_segment(x.segment<3>(3 * node), p, insertion.rest_lengths[k], insertion.max_forces[k]);
      Eigen::Matrix4d damping = Eigen::Matrix4d::Zero();
      if (damped) {
        // the tendon's own damping on dl/dt = g . (v_node, theta'), g = (-e, e . p')
        Eigen::Vector4d g, local_velocity = Eigen::Vector4d::Zero();
        g << -s.direction, s.direction.dot(p_rate);
        for (int d = 0; d < 3; ++d)
          if (dofs.dofs[d] >= 0) local_velocity[d] = velocity[dofs.dofs[d]];
        local_velocity[3] = angle_rate;
        double rate_damping = 0.0;
        s = muscle::viscous_tendon_segment(s, g.dot(local_velocity), insertion.damping_ratio, insertion.node_masses[k],
                                           rate_damping);
        damping = rate_damping * g * g.transpose();
      }
      visit(InsertionTendon{s, node, p_rate, dofs, insertion_tangent(s, p_rate, p_curvature), damping});
    }
  }
}

void MultiMuscleSystem::add_joint_forces(const Eigen::VectorXd& x, const Eigen::VectorXd& displacement,
                                         const Eigen::VectorXd& velocity, Eigen::VectorXd& force) const {
  const int q = joint_dof();
  const double angle = this->angle(displacement), rate = velocity[q];
  double joint_force = m_joint->body.generalized_force(angle, rate, m_joint->gravity);
  for_each_insertion_tendon(x, angle, velocity, [&](const InsertionTendon& t) {
    const muscle::TendonSegment& s = t.segment;
    // T e on the node, -T e . p' on the joint (T elastic plus viscous)
    Eigen::Vector4d pull;
    pull << s.tension * s.direction, -s.tension * s.direction.dot(t.point_rate);
    for (int d = 0; d < 3; ++d)
      if (t.dofs.dofs[d] >= 0) force[t.dofs.dofs[d]] += pull[d];
    joint_force += pull[3];
  });
  force[q] = joint_force;
}

void MultiMuscleSystem::cover_contact_pairs(const Eigen::VectorXd& x) const {
  const std::vector<std::pair<int, int>> pairs = m_contact->coupled_node_pairs(x, m_pattern_slack);
  std::vector<std::pair<int, int>> entries;
  for (const auto& [a, b] : pairs)
    for (int i = 0; i < 3; ++i) {
      const int row = m_dofs->free_index(3 * a + i);
      if (row < 0) continue;
      for (int j = 0; j < 3; ++j) {
        const int col = m_dofs->free_index(3 * b + j);
        if (col >= 0) entries.emplace_back(row, col);
      }
    }
  if (m_layout.add_couplings(entries)) fill_mass();
}

void MultiMuscleSystem::tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                 solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const {
  const Eigen::VectorXd x = (m_contact || m_joint) ? positions(displacement) : Eigen::VectorXd();
  if (m_contact) cover_contact_pairs(x);
  if (stiffness.nonZeros() != m_mass.nonZeros() || stiffness.rows() != size()) stiffness = m_mass;
  if (damping.nonZeros() != m_mass.nonZeros() || damping.rows() != size()) damping = m_mass;
  std::fill_n(stiffness.valuePtr(), stiffness.nonZeros(), 0.0);
  std::fill_n(damping.valuePtr(), damping.nonZeros(), 0.0);
  for (int i = 0; i < num_muscles(); ++i) {
    m_muscles[i].tangents(time, part(i, displacement), part(i, velocity), m_block_stiffness[i], m_block_damping[i]);
    m_layout.assign_block(i, m_block_stiffness[i], 1.0, stiffness);
    m_layout.assign_block(i, m_block_damping[i], 1.0, damping);
  }
  add_coupling_tangents(x, displacement, velocity, stiffness, damping);
}

void MultiMuscleSystem::add_coupling_tangents(const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                              solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const {
  if (!m_contact && !m_joint) return;
  add_coupling_tangents(positions(displacement), displacement, velocity, stiffness, damping);
}

void MultiMuscleSystem::add_coupling_tangents(const Eigen::VectorXd& x, const Eigen::VectorXd& displacement,
                                              const Eigen::VectorXd& velocity, solve::SparseMatrix& stiffness,
                                              solve::SparseMatrix& damping) const {
  if (m_contact) {
    MYOFEM_PROFILE_SCOPE("solve.jacobian.muscle_contact");
    fem::NodalBlockWriter k(*m_dofs, stiffness), c(*m_dofs, damping);
    m_contact->add_tangents(x, k, c);
  }
  if (m_joint) add_joint_tangents(x, angle(displacement), velocity, stiffness, damping);
}

void MultiMuscleSystem::add_joint_tangents(const Eigen::VectorXd& x, double angle, const Eigen::VectorXd& velocity,
                                           solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const {
  const rigid::HingedBody& body = m_joint->body;
  const int q = joint_dof();
  stiffness.coeffRef(q, q) += body.stiffness(angle, m_joint->gravity);
  damping.coeffRef(q, q) += body.damping_coefficient();
  for_each_insertion_tendon(x, angle, velocity, [&](const InsertionTendon& t) {
    const bool damped = !t.damping.isZero(0.0);
    const std::array<int, 4> index{t.dofs.dofs[0], t.dofs.dofs[1], t.dofs.dofs[2], q};
    for (int col = 0; col < 4; ++col) {
      if (index[col] < 0) continue;
      for (int row = 0; row < 4; ++row) {
        if (index[row] < 0) continue;
        stiffness.coeffRef(index[row], index[col]) += t.hessian(row, col);
        if (damped) damping.coeffRef(index[row], index[col]) += t.damping(row, col);
      }
    }
  });
}

Eigen::VectorXd MultiMuscleSystem::contact_forces(const Eigen::VectorXd& displacement,
                                                  const Eigen::VectorXd& velocity) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * num_nodes());
  if (m_contact) m_contact->add_forces(positions(displacement), nodal_velocities(velocity), f);
  return f;
}

double MultiMuscleSystem::deepest_penetration(const Eigen::VectorXd& displacement) const {
  return m_contact ? m_contact->deepest_penetration(positions(displacement)) : 0.0;
}

Eigen::VectorXd MultiMuscleSystem::applied_forces(double time, const Eigen::VectorXd& displacement,
                                                  const Eigen::VectorXd& velocity) const {
  Eigen::VectorXd forces(3 * num_nodes());
  for (int i = 0; i < num_muscles(); ++i)
    forces.segment(3 * m_node_offsets[i], 3 * (m_node_offsets[i + 1] - m_node_offsets[i])) =
        m_muscles[i].applied_forces(time, part(i, displacement), part(i, velocity));
  forces += contact_forces(displacement, velocity);
  if (m_joint) {
    // the insertion tendons' pull on their nodes, the viscous part included
    for_each_insertion_tendon(positions(displacement), angle(displacement), velocity, [&](const InsertionTendon& t) {
      forces.segment<3>(3 * t.node) += t.segment.tension * t.segment.direction;
    });
  }
  return forces;
}

double MultiMuscleSystem::insertion_force(int i, const Eigen::VectorXd& displacement) const {
  if (!m_joint) return 0.0;
  const Eigen::VectorXd x = positions(displacement);
  const double theta = angle(displacement);
  double total = 0.0;
  for (const MuscleInsertion& insertion : m_joint->insertions) {
    if (insertion.muscle != i) continue;
    const Eigen::Vector3d p = m_joint->body.joint.point(insertion.insertion, theta);
    for (std::size_t k = 0; k < insertion.nodes.size(); ++k) {
      const int node = m_node_offsets[i] + insertion.nodes[k];
      total += muscle::tendon_segment(x.segment<3>(3 * node), p, insertion.rest_lengths[k], insertion.max_forces[k]).tension;
    }
  }
  return total;
}

}  // namespace myofem::model
