#pragma once
/// @file nodal_block_writer.hpp
/// Adds 3 x 3 node-pair blocks (from fibers, tendons, contact) into a
/// free-DOF sparse matrix whose pattern already holds them (any two nodes of
/// one element are in the assembler's pattern), skipping fixed DOFs.

#include <Eigen/Core>

#include "fem/dof_map.hpp"
#include "fem/sparse_assembler.hpp"

namespace myofem::fem {

class NodalBlockWriter {
 public:
  /// @param[in] dofs the free-DOF numbering of `target` (not owned)
  /// @param[in,out] target matrix to add into (not owned)
  /// @param[in] scale factor applied to every block added
  NodalBlockWriter(const DofMap& dofs, SparseMatrix& target, double scale = 1.0)
      : m_dofs(dofs), m_target(target), m_scale(scale) {}

  /// target[3 row_node + i, 3 col_node + j] += scale * block(i, j).
  void add(int row_node, int col_node, const Eigen::Matrix3d& block) {
    for (int j = 0; j < 3; ++j) {
      const int col = m_dofs.free_index(3 * col_node + j);
      if (col < 0) continue;
      for (int i = 0; i < 3; ++i) {
        const int row = m_dofs.free_index(3 * row_node + i);
        if (row >= 0) m_target.coeffRef(row, col) += m_scale * block(i, j);
      }
    }
  }

  /// The four blocks of a two-node force element with G = d(force on a)/d(x_b):
  /// [[G, -G], [-G, G]].
  void add_pair(int node_a, int node_b, const Eigen::Matrix3d& block) {
    add(node_a, node_a, block);
    add(node_b, node_b, block);
    add(node_a, node_b, -block);
    add(node_b, node_a, -block);
  }

 private:
  const DofMap& m_dofs;
  SparseMatrix& m_target;
  double m_scale;
};

}  // namespace myofem::fem
