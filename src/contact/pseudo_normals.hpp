#pragma once
/// @file pseudo_normals.hpp
/// The angle-weighted pseudo-normals of a closed triangle surface (Baerentzen
/// and Aanaes 2005): a face's unit normal, an edge's sum of its two faces'
/// normals, a corner's sum of its faces' normals weighted by their angles
/// there. The sign of (x - q) . n at the closest point q, with n the
/// pseudo-normal of the feature q lies on, tells inside from outside exactly
/// on a closed, consistently oriented surface. A deforming surface keeps the
/// adjacency and recomputes the normals, O(#triangles).

#include <array>
#include <vector>

#include "contact/closest_point_on_triangle.hpp"
#include "contact/triangle_bvh.hpp"

namespace myofem::contact {

/// For each triangle t and edge k (corner k to corner (k + 1) % 3), the
/// triangle on the other side of that edge.
/// @throws std::invalid_argument when the surface is not closed and
///   consistently oriented (see closed_surface_problem)
std::vector<std::array<int, 3>> edge_neighbours(const Triangles& triangles);

class PseudoNormals {
 public:
  /// @param[in] neighbours edge_neighbours(triangles); kept as a copy
  PseudoNormals(const Triangles& triangles, std::vector<std::array<int, 3>> neighbours);

  /// Recomputes every normal for the vertices' current positions.
  /// @param[in] vertices #vertices x 3, cm; @param[in] triangles the ones given at construction
  void update(const Vertices& vertices, const Triangles& triangles);

  /// The pseudo-normal of `feature` of triangle t (unit for a face; not unit
  /// for an edge or a corner, only its direction counts).
  const Eigen::Vector3d& of(int t, TriangleFeature feature, const Triangles& triangles) const;

  const Eigen::Vector3d& face(int t) const { return m_faces[t]; }

 private:
  std::vector<std::array<int, 3>> m_neighbours;
  std::vector<Eigen::Vector3d> m_faces;    // unit, one per triangle (zero for a degenerate one)
  std::vector<Eigen::Vector3d> m_edges;    // 3 per triangle
  std::vector<Eigen::Vector3d> m_corners;  // one per vertex
};

}  // namespace myofem::contact
