#pragma once
/// @file elastic_body.hpp
/// The discretised elastic body: mesh, material, fixed DOFs, the reference
/// shape data at every integration point (computed once), and the global
/// matrices and vectors on the free DOFs. Immutable once built; the sparsity
/// pattern is built on first use (`info` validates and counts without it).

#include <Eigen/Core>

#include <memory>
#include <mutex>
#include <vector>

#include "fem/dof_map.hpp"
#include "fem/element_geometry.hpp"
#include "fem/linear_elastic.hpp"
#include "fem/mesh.hpp"
#include "fem/sparse_assembler.hpp"

namespace myofem::fem {

/// Isotropic material constants (cgs).
struct MaterialConstants {
  double youngs_modulus;  ///< E, dyne/cm^2
  double poisson_ratio;   ///< nu
  double density;         ///< rho, g/cm^3
};

class ElasticBody {
 public:
  /// Checks every element's Jacobian and precomputes the shape data.
  /// Throws InputError (naming the mesh file, the element id and the natural
  /// point) for a degenerate or inverted element.
  /// @param[in] mesh taken by value and owned
  /// @param[in] fixed_dofs full DOF indices held at zero displacement
  /// @param[in] points_per_direction Gauss points per direction (3 = C3D20)
  ElasticBody(Mesh mesh, const MaterialConstants& material, const std::vector<int>& fixed_dofs,
              int points_per_direction = 3);

  const Mesh& mesh() const { return m_mesh; }
  const DofMap& dofs() const { return m_dofs; }
  /// The free-DOF sparsity pattern and scatter, built on the first call (thread-safe).
  const SparseAssembler& assembler() const;
  const MaterialConstants& material() const { return m_material; }
  /// Reference shape data of element e at its integration points.
  const std::vector<PointShape>& shapes(int element) const { return m_shapes[element]; }

  /// Linear stiffness on the free DOFs, dyne/cm.
  SparseMatrix stiffness() const;
  /// Consistent mass on the free DOFs, g.
  SparseMatrix consistent_mass() const;
  /// HRZ-lumped mass diagonal on the free DOFs, g.
  Eigen::VectorXd lumped_mass() const;
  /// The same as a matrix in the pattern of stiffness() (zeros off the diagonal), g.
  SparseMatrix lumped_mass_matrix() const;
  /// The HRZ-lumped mass at each of `nodes` (its x entry; the three are
  /// equal), g, integrating only the elements around them.
  std::vector<double> lumped_node_masses(const std::vector<int>& nodes) const;
  /// Consistent body force of a uniform acceleration on the free DOFs, dyne.
  Eigen::VectorXd body_force(const Eigen::Vector3d& acceleration) const;
  /// K u for a full-length displacement u (fixed entries may be non-zero),
  /// restricted to the free DOFs, dyne.
  Eigen::VectorXd stiffness_times(const Eigen::VectorXd& full_displacement) const;
  /// Total mass, g.
  double total_mass() const;

 private:
  Mesh m_mesh;
  MaterialConstants m_material;
  ElasticityMatrix m_elasticity;
  DofMap m_dofs;
  std::vector<std::vector<PointShape>> m_shapes;
  mutable std::once_flag m_assembler_built;
  mutable std::unique_ptr<const SparseAssembler> m_assembler;
};

}  // namespace myofem::fem
