#pragma once
/// @file mesh_distance.hpp
/// The signed distance to a closed triangle mesh: the closest triangle from a
/// bounding-volume hierarchy, the sign from the angle-weighted pseudo-normal
/// of the closest feature (face, edge or corner; Baerentzen and Aanaes 2005),
/// which is exact for a closed, consistently oriented surface. Pseudo-normals
/// and the tree are computed once.
///
/// The field is smooth except on the medial axis and where the closest point
/// is an edge or corner at distance -> 0 (its Hessian grows as 1/|d| there,
/// exactly as the distance to a sharp edge does). Inside, under a sharp convex
/// edge, the medial axis starts at the edge itself: the normal flips between
/// the two faces across the bisector, so a point pressed *into* a knife edge
/// sees a discontinuous force (Newton statics may then stall; dynamics copes).
/// Finely tessellated smooth meshes are unaffected in practice, and a point
/// that rests in the margin layer (F < k margin / 2) never reaches the inside.

#include <memory>
#include <string>
#include <vector>

#include "contact/pseudo_normals.hpp"
#include "contact/signed_distance.hpp"
#include "contact/triangle_bvh.hpp"

namespace myofem::contact {

/// Why the mesh does not bound a solid ("" when it does): every edge must be
/// shared by exactly two triangles that run along it in opposite directions.
std::string closed_surface_problem(const Triangles& triangles);

/// The volume a closed surface encloses, cm^3: > 0 when its triangles run
/// counter-clockwise seen from outside, < 0 when they all run the other way.
double signed_volume(const Vertices& vertices, const Triangles& triangles);

class MeshDistance final : public SignedDistance {
 public:
  /// @param[in] vertices world positions, cm
  /// @param[in] triangles counter-clockwise seen from outside, or all
  ///   clockwise (an inward-facing file is flipped: the enclosed volume decides)
  /// @throws std::invalid_argument when the mesh is not closed (see
  ///   closed_surface_problem) or encloses no volume
  MeshDistance(const Vertices& vertices, const Triangles& triangles);
  DistanceSample evaluate(const Eigen::Vector3d& x) const override;
  std::string shape() const override { return "mesh"; }

  int num_triangles() const { return static_cast<int>(m_triangles.rows()); }
  /// The enclosed volume, cm^3 (> 0).
  double volume() const { return m_volume; }
  const TriangleBvh& bvh() const { return *m_bvh; }

 private:
  Vertices m_vertices;
  Triangles m_triangles;
  std::unique_ptr<PseudoNormals> m_normals;
  std::unique_ptr<TriangleBvh> m_bvh;
  double m_volume = 0.0;
};

}  // namespace myofem::contact
