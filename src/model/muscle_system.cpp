#include "model/muscle_system.hpp"

#include "fem/nodal_block_writer.hpp"
#include "solve/shared_pattern_product.hpp"
#include "util/profiler.hpp"

namespace myofem::model {

ElasticOperators make_elastic_operators(const fem::ElasticBody& body, const Eigen::Vector3d& gravity,
                                        const Eigen::VectorXd& nodal_force, double mass_damping,
                                        double stiffness_damping, bool lumped_mass,
                                        std::optional<fem::NonlinearModel> nonlinear) {
  // Eigen 3.4's SparseMatrix has no move assignment: swap the assembled
  // matrices in rather than copy them
  ElasticOperators ops;
  {
    solve::SparseMatrix stiffness = body.stiffness();
    solve::SparseMatrix mass = lumped_mass ? body.lumped_mass_matrix() : body.consistent_mass();
    ops.stiffness.swap(stiffness);
    ops.mass.swap(mass);
  }
  {
    MYOFEM_PROFILE_SCOPE("assembly.damping");
    // K and M share the assembler's pattern: C = alpha M + beta K value by
    // value, as Eigen's sparse sum computes it, without merging two patterns
    ops.damping = ops.mass;
    const double* m = ops.mass.valuePtr();
    const double* k = ops.stiffness.valuePtr();
    double* c = ops.damping.valuePtr();
    for (Eigen::Index i = 0; i < ops.damping.nonZeros(); ++i) c[i] = mass_damping * m[i] + stiffness_damping * k[i];
  }
  {
    MYOFEM_PROFILE_SCOPE("assembly.loads");
    ops.external_force = body.body_force(gravity) + body.dofs().restrict(nodal_force);
  }
  ops.stiffness_damping = stiffness_damping;
  if (nonlinear) {
    MYOFEM_PROFILE_SCOPE("assembly.nonlinear");
    ops.nonlinear = std::make_shared<fem::NonlinearElasticity>(body, *nonlinear);
  }
  return ops;
}

MuscleSystem::MuscleSystem(const fem::ElasticBody& body, const ElasticOperators& operators,
                           std::optional<muscle::FiberBundle> fibers, muscle::TendonSet tendons,
                           muscle::Activation activation)
    : m_body(body),
      m_operators(operators),
      m_fibers(std::move(fibers)),
      m_tendons(std::move(tendons)),
      m_activation(std::move(activation)) {
  const auto& nodes = body.mesh().nodes;
  m_reference = Eigen::Map<const Eigen::VectorXd>(nodes.data(), nodes.size());
  m_x.resize(m_reference.size());
  m_v.resize(m_reference.size());
  m_nodal.resize(m_reference.size());
  m_fused_elastic_damping = solve::same_pattern(operators.stiffness, operators.damping);
  m_no_matrix.resize(operators.stiffness.rows(), operators.stiffness.cols());
}

void MuscleSystem::load_nodal_state(const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity) const {
  const auto& free_to_full = m_body.dofs().free_to_full();
  m_x = m_reference;
  m_v.setZero();
  for (std::size_t i = 0; i < free_to_full.size(); ++i) {
    m_x[free_to_full[i]] += displacement[i];
    m_v[free_to_full[i]] = velocity[i];
  }
}

Eigen::VectorXd MuscleSystem::positions(const Eigen::VectorXd& displacement) const {
  return m_reference + m_body.dofs().expand(displacement);
}

void MuscleSystem::force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                         Eigen::VectorXd& force) const {
  MYOFEM_PROFILE_SCOPE("solve.force");
  // elastic, damping and external parts on the free DOFs
  force = m_operators.external_force;
  if (m_operators.nonlinear) {
    m_elastic.resize(force.size());
    m_operators.nonlinear->internal_force(m_body.dofs().expand(displacement), m_elastic);
    force -= m_elastic;
    force.noalias() -= m_operators.damping * velocity;
  } else if (m_fused_elastic_damping) {
    solve::add_shared_pattern_product(m_operators.stiffness, displacement, -1.0, m_operators.damping, velocity, -1.0, force);
  } else {
    force.noalias() -= m_operators.stiffness * displacement;
    force.noalias() -= m_operators.damping * velocity;
  }

  add_nodal_forces(time, displacement, velocity, force);
}

void MuscleSystem::add_nodal_forces(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                    Eigen::VectorXd& force) const {
  // fibers and tendons act on nodes: evaluate on full vectors, then restrict
  if (!has_nodal_forces()) return;
  MYOFEM_PROFILE_SCOPE("solve.force.fibers_tendons");
  const auto& dofs = m_body.dofs();
  load_nodal_state(displacement, velocity);
  m_nodal.setZero();
  const double activation = m_activation(time);
  const double beta = m_operators.stiffness_damping;
  if (m_fibers) {
    m_fibers->add_forces(m_x, m_v, activation, m_nodal);
    if (beta > 0.0) m_fibers->add_stiffness_damping(m_x, m_v, activation, beta, m_nodal);
  }
  // a tendon's damping is its own (Kelvin-Voigt), not the tissue's beta
  m_tendons.add_forces(m_x, m_v, time, m_nodal);
  if (m_contact) m_contact->add_forces(m_x, m_v, m_nodal);
  for (int i = 0; i < dofs.num_free(); ++i) force[i] += m_nodal[dofs.free_to_full()[i]];
}

void MuscleSystem::tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                            solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const {
  if (m_operators.nonlinear) {
    stiffness = m_operators.stiffness;
    for (int k = 0; k < stiffness.nonZeros(); ++k) stiffness.valuePtr()[k] = 0.0;
    m_operators.nonlinear->add_tangent(m_body.dofs().expand(displacement), stiffness);
  } else {
    stiffness = m_operators.stiffness;
  }
  damping = m_operators.damping;
  add_nodal_tangents(time, displacement, velocity, stiffness, damping);
}

void MuscleSystem::add_nodal_tangents(double time, const Eigen::VectorXd& displacement,
                                      const Eigen::VectorXd& velocity, solve::SparseMatrix& stiffness,
                                      solve::SparseMatrix& damping) const {
  if (!has_nodal_forces()) return;
  const auto& dofs = m_body.dofs();
  load_nodal_state(displacement, velocity);
  fem::NodalBlockWriter k(dofs, stiffness), c(dofs, damping);
  if (m_contact) m_contact->add_tangents(m_x, k, c);
  const double activation = m_activation(time);
  if (m_fibers) m_fibers->add_tangents(m_x, m_v, activation, k, c);
  m_tendons.add_tangents(m_x, m_v, time, k, c);
  const double beta = m_operators.stiffness_damping;
  if (beta > 0.0 && m_fibers) {
    fem::NodalBlockWriter c_beta(dofs, damping, beta);
    m_fibers->add_rest_stiffness(m_x, activation, c_beta);
  }
}

void MuscleSystem::remainder_force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                   Eigen::VectorXd& force) const {
  if (m_operators.nonlinear) {
    MYOFEM_PROFILE_SCOPE("solve.force");
    m_operators.nonlinear->internal_force(m_body.dofs().expand(displacement), force);
    force = -force;
  } else {
    force.setZero();
  }
  add_nodal_forces(time, displacement, velocity, force);
}

namespace {

/// Sets every stored value to zero, keeping the pattern (compressed or not).
void zero_values(solve::SparseMatrix& matrix) {
  for (int j = 0; j < matrix.outerSize(); ++j)
    for (solve::SparseMatrix::InnerIterator it(matrix, j); it; ++it) it.valueRef() = 0.0;
}

/// Room for the nodal blocks in each column of an empty matrix: its entries
/// are then inserted in place as the contributors add them (an insertion into
/// a compressed matrix moves every entry after it). A node's column meets its
/// fiber neighbours' and a colliding vertex's host element's nodes.
void reserve_nodal_pattern(solve::SparseMatrix& matrix) {
  constexpr int entries_per_column = 64;
  if (matrix.nonZeros() == 0) matrix.reserve(Eigen::VectorXi::Constant(matrix.cols(), entries_per_column));
}

}  // namespace

void MuscleSystem::remainder_tangents(double time, const Eigen::VectorXd& displacement,
                                      const Eigen::VectorXd& velocity, solve::SparseMatrix& stiffness,
                                      solve::SparseMatrix& damping) const {
  if (m_operators.nonlinear) {
    // the elastic tangent fills the assembler's pattern
    if (stiffness.nonZeros() != m_operators.stiffness.nonZeros() || !stiffness.isCompressed())
      stiffness = m_operators.stiffness;
    zero_values(stiffness);
    m_operators.nonlinear->add_tangent(m_body.dofs().expand(displacement), stiffness);
  } else {
    // only the nodal forces' entries: the pattern grows as they insert
    reserve_nodal_pattern(stiffness);
    zero_values(stiffness);
  }
  reserve_nodal_pattern(damping);
  zero_values(damping);
  add_nodal_tangents(time, displacement, velocity, stiffness, damping);
}

bool MuscleSystem::symmetric_tangents() const {
  const bool elastic_symmetric = !m_operators.nonlinear || m_operators.nonlinear->symmetric_tangent();
  return elastic_symmetric && (!m_fibers || !m_fibers->properties().force_velocity) && !m_tendons.damped();
}

Eigen::VectorXd MuscleSystem::applied_forces(double time, const Eigen::VectorXd& displacement,
                                            const Eigen::VectorXd& velocity) const {
  Eigen::VectorXd forces = m_body.dofs().expand(m_operators.external_force);
  const Eigen::VectorXd x = positions(displacement), v = full(velocity);
  if (m_fibers) m_fibers->add_forces(x, v, m_activation(time), forces);
  m_tendons.add_forces(x, v, time, forces);
  if (m_contact) m_contact->add_forces(x, v, forces);
  return forces;
}

double MuscleSystem::muscle_force(int group, double time, const Eigen::VectorXd& displacement,
                                  const Eigen::VectorXd& velocity) const {
  return m_tendons.reaction(group, positions(displacement), full(velocity), time).norm();
}

}  // namespace myofem::model
