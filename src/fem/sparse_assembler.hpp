#pragma once
/// @file sparse_assembler.hpp
/// The sparsity pattern of the free-DOF system matrices, built once from the
/// mesh connectivity, and the scatter of element matrices into it. Refilling
/// values in a fixed pattern avoids triplet handling on every assembly, which
/// otherwise dominates assembly time.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <vector>

#include "fem/dof_map.hpp"
#include "fem/hex20.hpp"
#include "fem/mesh.hpp"

namespace myofem::fem {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class SparseAssembler {
 public:
  /// Builds the pattern: both triangles, every DOF pair sharing an element,
  /// rows sorted in each column. Keeps a reference to neither argument.
  SparseAssembler(const Mesh& mesh, const DofMap& dofs);

  /// A compressed matrix with the pattern and all values zero.
  SparseMatrix zero_matrix() const;

  /// A matrix with the pattern, `diagonal` on the diagonal and zeros elsewhere.
  /// @param[in] diagonal #free values
  SparseMatrix diagonal_matrix(const Eigen::VectorXd& diagonal) const;

  /// target += element matrix of element `element`, skipping fixed DOFs.
  /// @param[in,out] target a matrix made by zero_matrix()
  void add_element_matrix(int element, const hex20::ElementMatrix& matrix, SparseMatrix& target) const;

  /// target += element vector, restricted to the free DOFs.
  /// @param[in,out] target free-DOF vector
  void add_element_vector(int element, const hex20::ElementVector& vector, Eigen::VectorXd& target) const;

  /// Free DOF index of each of element e's 60 DOFs (-1 where fixed).
  const int* element_free_dofs(int element) const {
    return &m_element_dofs[static_cast<std::size_t>(element) * hex20::num_dofs];
  }

 private:
  int m_size = 0;                    // free DOFs
  std::vector<int> m_outer;          // compressed column starts, m_size + 1
  std::vector<int> m_inner;          // row of each value slot
  std::vector<int> m_element_dofs;   // #elements x 60 free DOF indices
  std::vector<int> m_element_slots;  // #elements x 60 x 60 value indices or -1
};

}  // namespace myofem::fem
