#include "model/multi_muscle_split.hpp"

namespace myofem::model {

namespace {

/// Appends a muscle's block (its own DOFs) at `offset` of the state.
void add_block(const solve::SparseMatrix& block, int offset, std::vector<Eigen::Triplet<double>>& entries) {
  for (Eigen::Index k = 0; k < block.outerSize(); ++k)
    for (solve::SparseMatrix::InnerIterator it(block, k); it; ++it)
      entries.emplace_back(offset + static_cast<int>(it.row()), offset + static_cast<int>(it.col()), it.value());
}

/// The muscles' blocks as one n x n matrix.
template <class Block>
solve::SparseMatrix block_diagonal(const MultiMuscleSystem& system, Block block) {
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < system.num_muscles(); ++i) add_block(block(system.muscle(i)), system.dof_offset(i), entries);
  solve::SparseMatrix out(system.size(), system.size());
  out.setFromTriplets(entries.begin(), entries.end());
  out.makeCompressed();
  return out;
}

}  // namespace

MultiMuscleSplit::MultiMuscleSplit(const MultiMuscleSystem& system, const MultiMuscleSplit* same_linear_part)
    : m_system(system) {
  if (same_linear_part) {
    m_linear = same_linear_part->m_linear;
  } else {
    auto linear = std::make_shared<LinearPart>();
    linear->stiffness = block_diagonal(system, [](const MuscleSystem& m) -> const solve::SparseMatrix& {
      return m.linear_stiffness();
    });
    linear->damping = block_diagonal(system, [](const MuscleSystem& m) -> const solve::SparseMatrix& {
      return m.linear_damping();
    });
    linear->force = Eigen::VectorXd::Zero(system.size());
    for (int i = 0; i < system.num_muscles(); ++i)
      linear->force.segment(system.dof_offset(i), system.muscle(i).size()) = system.muscle(i).constant_force();
    m_linear = std::move(linear);
  }
  const auto m = static_cast<std::size_t>(system.num_muscles());
  m_stiffness.resize(m);
  m_damping.resize(m);
  m_force.resize(m);
  for (int i = 0; i < system.num_muscles(); ++i) {  // each muscle's remainder grows its own pattern in these
    m_stiffness[i].resize(system.muscle(i).size(), system.muscle(i).size());
    m_damping[i].resize(system.muscle(i).size(), system.muscle(i).size());
  }
}

void MultiMuscleSplit::remainder_force(double time, const Eigen::VectorXd& displacement,
                                       const Eigen::VectorXd& velocity, Eigen::VectorXd& force) const {
  force.setZero(m_system.size());
  for (int i = 0; i < m_system.num_muscles(); ++i) {
    const MuscleSystem& muscle = m_system.muscle(i);
    m_force[i].resize(muscle.size());
    muscle.remainder_force(time, m_system.part(i, displacement), m_system.part(i, velocity), m_force[i]);
    force.segment(m_system.dof_offset(i), muscle.size()) = m_force[i];
  }
  m_system.add_coupling_forces(displacement, velocity, force);
}

void MultiMuscleSplit::remainder_tangents(double time, const Eigen::VectorXd& displacement,
                                          const Eigen::VectorXd& velocity, solve::SparseMatrix& stiffness,
                                          solve::SparseMatrix& damping) const {
  const int n = m_system.size();
  for (int i = 0; i < m_system.num_muscles(); ++i)
    m_system.muscle(i).remainder_tangents(time, m_system.part(i, displacement), m_system.part(i, velocity),
                                          m_stiffness[i], m_damping[i]);
  for (solve::SparseMatrix* target : {&stiffness, &damping}) {
    const std::vector<solve::SparseMatrix>& blocks = target == &stiffness ? m_stiffness : m_damping;
    // the pattern only grows (the projection keys its rows to the pattern's size): the last one's entries stay, zero
    m_entries.clear();
    if (target->rows() == n)
      for (Eigen::Index k = 0; k < target->outerSize(); ++k)
        for (solve::SparseMatrix::InnerIterator it(*target, k); it; ++it)
          m_entries.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), 0.0);
    for (int i = 0; i < m_system.num_muscles(); ++i) add_block(blocks[i], m_system.dof_offset(i), m_entries);
    target->resize(n, n);
    target->setFromTriplets(m_entries.begin(), m_entries.end());
  }
  m_system.add_coupling_tangents(displacement, velocity, stiffness, damping);
  stiffness.makeCompressed();
  damping.makeCompressed();
}

}  // namespace myofem::model
