#pragma once
/// @file deformed_boundary.hpp
/// One body's outer surface in its current shape, the target of contact
/// from other bodies: its C3D20 boundary faces, each split into six
/// triangles through its eight nodes (fem::boundary_triangles), so that the
/// surface passes through every boundary node and moves exactly with them.
/// Adjacency and the tree are built once on the rest shape; refit() moves
/// vertices, pseudo-normals and boxes to new positions in O(#faces).
///
/// Why triangles through the nodes rather than the quadratic faces
/// themselves: the closest point on a triangle is closed-form (no Newton
/// projection onto a curved patch that may fail to converge or land on the
/// wrong sheet), the sign from angle-weighted pseudo-normals is exact for a
/// closed triangle surface, and the distance's derivatives in the nodes are
/// short exact formulas (point_triangle_distance.hpp), so the contact
/// Jacobian is exact for the surface used. The cost is geometric: a
/// quadratic edge of length h bent to radius R departs from its two chords
/// by at most (h/2)^2 / (8 R) (0.016 cm for h = 1 cm, R = 2 cm), less than
/// a usual contact margin, and the triangles are exactly the ones `render`
/// draws for the mesh. The triangles meet at creases, and where a crease is
/// concave (a point pressing a dimple into the other body) the closest
/// triangle changes across its bisector and a closest-point force would
/// jump; the quadratic faces would not spare that, since neighbouring
/// elements meet at creases too. blended_penalty.hpp keeps the force
/// continuous at both kinds.

#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

#include "contact/point_triangle_distance.hpp"
#include "contact/pseudo_normals.hpp"
#include "contact/triangle_bvh.hpp"
#include "fem/boundary_faces.hpp"

namespace myofem::contact {

class DeformedBoundary {
 public:
  /// @param[in] faces the body's boundary faces (fem::boundary_faces), node indices of the body
  /// @param[in] rest_positions 3 #nodes reference positions, cm; an inward-oriented
  ///   surface (elements of negative orientation) is turned
  /// @throws std::invalid_argument without faces, or when the faces do not
  ///   close (e.g. elements that meet along an edge only)
  DeformedBoundary(const std::vector<fem::BoundaryFace>& faces, const Eigen::Ref<const Eigen::VectorXd>& rest_positions);

  /// Moves the surface to the body's current node positions (3 #nodes, cm).
  void refit(const Eigen::Ref<const Eigen::VectorXd>& positions);

  /// The closest point of the surface to x and its signed distance.
  struct Hit {
    int triangle = -1;
    std::array<int, 3> nodes{};  ///< the triangle's corners, node indices of the body
    TrianglePoint closest;
    double distance = 0.0;       ///< cm, < 0 inside the body
  };
  Hit closest(const Eigen::Vector3d& x) const;

  /// Every triangle whose closest point lies within `radius` of x, each with
  /// its own signed distance (its closest feature's pseudo-normal deciding
  /// the sign), in increasing triangle order (into `out`, cleared first).
  void within(const Eigen::Vector3d& x, double radius, std::vector<Hit>& out) const;

  /// Whether a ball of `radius` (cm) around x may come within `reach` of the
  /// surface or inside it: false only when it is outside the surface's box
  /// by more than radius + reach.
  bool may_reach(const Eigen::Vector3d& x, double radius, double reach) const;
  /// How far x is outside the surface's box, cm (0 inside it): a lower bound
  /// on its distance from the surface, and outside it where positive.
  double box_gap(const Eigen::Vector3d& x) const;

  /// The distance at a hit with its gradient and Hessian in
  /// [x; corner nodes] (point_triangle_distance.hpp).
  PointTriangleDistance distance(const Eigen::Vector3d& x, const Hit& hit, bool with_hessian) const;

  /// The nodes on the surface, ascending.
  const std::vector<int>& nodes() const { return m_nodes; }
  int num_faces() const { return m_num_faces; }
  int num_triangles() const { return static_cast<int>(m_triangles.rows()); }

 private:
  Hit hit_of(const ClosestTriangle& found, const Eigen::Vector3d& x) const;

  std::vector<int> m_nodes;  // vertex -> node
  Triangles m_triangles;     // vertex indices
  int m_num_faces = 0;
  Vertices m_vertices;
  std::unique_ptr<PseudoNormals> m_normals;
  std::unique_ptr<TriangleBvh> m_bvh;
  mutable std::vector<ClosestTriangle> m_found;  // scratch for within()
};

}  // namespace myofem::contact
