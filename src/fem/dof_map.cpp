#include "fem/dof_map.hpp"

#include <cassert>

namespace myofem::fem {

DofMap::DofMap(int num_nodes) : DofMap(num_nodes, {}) {}

DofMap::DofMap(int num_nodes, const std::vector<int>& fixed_dofs)
    : m_full_to_free(3 * num_nodes, 0) {
  for (int dof : fixed_dofs) m_full_to_free.at(dof) = -1;
  for (int dof = 0; dof < num_full(); ++dof) {
    if (m_full_to_free[dof] < 0) continue;
    m_full_to_free[dof] = static_cast<int>(m_free_to_full.size());
    m_free_to_full.push_back(dof);
  }
}

Eigen::VectorXd DofMap::restrict(const Eigen::VectorXd& full) const {
  assert(full.size() == num_full());
  Eigen::VectorXd out(num_free());
  for (int i = 0; i < num_free(); ++i) out[i] = full[m_free_to_full[i]];
  return out;
}

Eigen::VectorXd DofMap::expand(const Eigen::VectorXd& free, const Eigen::VectorXd& prescribed) const {
  assert(free.size() == num_free() && prescribed.size() == num_full());
  Eigen::VectorXd out = prescribed;
  for (int i = 0; i < num_free(); ++i) out[m_free_to_full[i]] = free[i];
  return out;
}

Eigen::VectorXd DofMap::expand(const Eigen::VectorXd& free) const {
  return expand(free, Eigen::VectorXd::Zero(num_full()));
}

}  // namespace myofem::fem
