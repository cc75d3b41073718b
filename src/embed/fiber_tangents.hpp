#pragma once
/// @file fiber_tangents.hpp
/// The muscle fibers' direction at each vertex of an embedded surface,
/// carried through the same free-form deformation as the vertex: with k the
/// natural direction the fibers of the vertex's element run along,
/// \f$ t = \partial x / \partial \xi_k = \sum_i x_i\, \partial N_i / \partial \xi_k (\xi) \f$,
/// the deformed image of the fibers' rest direction (up to length). Used to
/// shade the surface along the fibers.

#include <Eigen/SparseCore>

#include <vector>

#include "embed/surface_embedding.hpp"
#include "fem/mesh.hpp"

namespace myofem::embed {

class FiberTangents {
 public:
  FiberTangents() = default;

  /// The weights of every vertex of `embedding` (made in `mesh`).
  /// @param[in] element_direction #elements: the natural direction (0 xi,
  ///   1 eta, 2 zeta) of each element's fibers, -1 for an element without fibers
  FiberTangents(const SurfaceEmbedding& embedding, const fem::Mesh& mesh, const std::vector<int>& element_direction);
  /// The same for points given by their elements and natural coordinates
  /// (the mesh's own nodes, for its outer faces).
  /// @param[in] elements #points element indices
  /// @param[in] natural_coords #points x 3
  FiberTangents(const std::vector<int>& elements, const SurfaceEmbedding::Positions& natural_coords,
                const fem::Mesh& mesh, const std::vector<int>& element_direction);

  /// #vertices x 3 fiber directions at the nodes' current positions (not
  /// unit; zero at vertices in elements without fibers).
  /// @param[in] node_positions #nodes x 3, cm
  SurfaceEmbedding::Positions tangents(const Eigen::Ref<const SurfaceEmbedding::Positions>& node_positions) const;

  bool empty() const { return m_gradients.rows() == 0; }

 private:
  SurfaceEmbedding::Interpolation m_gradients;  ///< #vertices x #nodes, dN_i/dxi_k
};

}  // namespace myofem::embed
