#pragma once
/// @file surface_embedding.hpp
/// A surface that rides on the FEM mesh by free-form deformation: each vertex
/// is located once in the rest mesh (element e, natural coordinates xi), and
/// every frame \f$ x = \sum_i N_i(\xi)\, x_i \f$ over the nodes of e.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <string>
#include <vector>

#include "embed/surface_mesh.hpp"
#include "fem/mesh.hpp"

namespace myofem::embed {

class SurfaceEmbedding {
 public:
  /// #vertices x 3 or #nodes x 3 positions, cm.
  using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  /// #vertices x #nodes shape-function weights, one row per vertex with the
  /// 20 values N_i(xi) of its element in the columns of the element's nodes.
  using Interpolation = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  SurfaceEmbedding() = default;

  /// Locates every vertex of `surface` in `rest_mesh` (see PointLocator):
  /// - inside an element (all |xi_k| <= 1 + 1e-9): exact natural coordinates;
  /// - outside every element but within `tolerance` of one: the nearest
  ///   element and the unclamped (extrapolated) xi with x(xi) = the vertex, so
  ///   rigid and affine motions of the mesh move the vertex exactly; should
  ///   Newton fail there, the nearest point's clamped xi (off by at most
  ///   `tolerance`);
  /// - farther out: an error.
  /// The weights are computed once here; nothing refers to the inputs after.
  /// @param[in] rest_mesh the reference configuration the surface was modelled in
  /// @param[in] surface the surface, cm, in the same frame as rest_mesh
  /// @param[in] tolerance how far outside the mesh a vertex may lie, cm, >= 0
  /// @param[in] surface_name_for_errors named in messages, e.g. "frog.obj"
  /// @throws InputError with an empty location and the reason
  ///   "surface 'frog.obj': 12 vertices lie outside the mesh by more than
  ///   0.05 cm (worst 0.31 cm); the farthest is at (x, y, z) cm" (the scene
  ///   layer rethrows it with its own file:line), or when the mesh has no
  ///   elements
  /// @throws std::invalid_argument when tolerance is negative or not finite
  static SurfaceEmbedding embed(const fem::Mesh& rest_mesh, const TriangleMesh& surface,
                                double tolerance, const std::string& surface_name_for_errors);

  /// The deformed vertices, x = S X: a sparse product, 20 terms per vertex.
  /// @param[in] current_node_positions #nodes x 3 current node positions, cm
  ///   (rows as in the rest mesh)
  /// @return #vertices x 3 vertex positions, cm
  /// @throws std::invalid_argument when the row count is not #nodes
  Positions deform(const Eigen::Ref<const Positions>& current_node_positions) const;

  int num_vertices() const { return static_cast<int>(m_elements.size()); }
  /// Nodes of the mesh the surface was embedded in.
  int num_nodes() const { return static_cast<int>(m_interpolation.cols()); }
  /// Vertices outside every element, placed by extrapolation or clamping.
  int num_outside() const { return m_num_outside; }

  /// #vertices element index of each vertex (0-based rows of Mesh::elements).
  const std::vector<int>& elements() const { return m_elements; }
  /// #vertices x 3 natural coordinates of each vertex in its element.
  const Positions& natural_coords() const { return m_natural_coords; }
  /// #vertices distance from each vertex to the mesh, 0 inside, cm.
  const Eigen::VectorXd& outside_distances() const { return m_outside_distances; }
  /// The #vertices x #nodes weights S of deform().
  const Interpolation& interpolation() const { return m_interpolation; }

 private:
  std::vector<int> m_elements;           ///< #vertices element indices
  Positions m_natural_coords;            ///< #vertices x 3 natural coordinates
  Eigen::VectorXd m_outside_distances;   ///< #vertices distances to the mesh, cm
  Interpolation m_interpolation;         ///< #vertices x #nodes weights
  int m_num_outside = 0;
};

}  // namespace myofem::embed
