#pragma once
/// @file dof_map.hpp
/// Numbering of the free degrees of freedom. Fixed DOFs are eliminated from
/// the system (not penalised): global vectors on the full 3n DOFs restrict to
/// the free ones and expand back with the prescribed values.

#include <Eigen/Core>

#include <vector>

namespace myofem::fem {

class DofMap {
 public:
  /// All DOFs free.
  explicit DofMap(int num_nodes);
  /// @param[in] num_nodes nodes of the mesh
  /// @param[in] fixed_dofs full DOF indices (3 * node + component) held fixed
  DofMap(int num_nodes, const std::vector<int>& fixed_dofs);

  int num_full() const { return static_cast<int>(m_full_to_free.size()); }
  int num_free() const { return static_cast<int>(m_free_to_full.size()); }
  /// Free index of a full DOF, or -1 when it is fixed.
  int free_index(int full_dof) const { return m_full_to_free[full_dof]; }
  bool is_fixed(int full_dof) const { return m_full_to_free[full_dof] < 0; }
  const std::vector<int>& free_to_full() const { return m_free_to_full; }

  /// The free entries of a full vector.
  Eigen::VectorXd restrict(const Eigen::VectorXd& full) const;
  /// A full vector with `free` at the free DOFs and `prescribed` (full length)
  /// at the fixed ones.
  Eigen::VectorXd expand(const Eigen::VectorXd& free, const Eigen::VectorXd& prescribed) const;
  /// A full vector with zeros at the fixed DOFs.
  Eigen::VectorXd expand(const Eigen::VectorXd& free) const;

 private:
  std::vector<int> m_full_to_free;
  std::vector<int> m_free_to_full;
};

}  // namespace myofem::fem
