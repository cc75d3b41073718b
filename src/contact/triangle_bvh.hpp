#pragma once
/// @file triangle_bvh.hpp
/// A bounding-volume hierarchy (axis-aligned boxes, median splits) over the
/// triangles of a mesh, built once, answering "which triangle is closest to
/// x" by branch and bound in O(log n) for well-shaped meshes. A deforming
/// mesh (a muscle's boundary) keeps its tree and refits the boxes to the
/// moved vertices in O(n): the tree stays correct, only less tight as the
/// shape departs from the one it was built on.

#include <Eigen/Core>

#include <vector>

#include "contact/closest_point_on_triangle.hpp"

namespace myofem::contact {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct ClosestTriangle {
  int triangle = -1;
  TrianglePoint closest;
  double squared_distance = 0.0;
};

class TriangleBvh {
 public:
  /// Keeps copies of the vertices and triangles. @throws std::invalid_argument without triangles
  TriangleBvh(Vertices vertices, Triangles triangles);

  ClosestTriangle closest(const Eigen::Vector3d& x) const;

  /// Moves the vertices (same count, same triangles) and recomputes every
  /// box bottom-up over the unchanged tree, O(#triangles).
  /// @throws std::invalid_argument when the vertex count differs
  void refit(const Vertices& vertices);

  /// The box around every triangle (the root's), cm.
  const Eigen::Vector3d& lower() const { return m_nodes.front().lower; }
  const Eigen::Vector3d& upper() const { return m_nodes.front().upper; }
  const Vertices& vertices() const { return m_vertices; }

  /// Every triangle whose closest point lies within `radius` of x, with
  /// that point, in increasing triangle order (appended to `out`, cleared first).
  void within(const Eigen::Vector3d& x, double radius, std::vector<ClosestTriangle>& out) const;

  /// The same by visiting every triangle (for tests and as a reference).
  ClosestTriangle closest_brute_force(const Eigen::Vector3d& x) const;

  int num_nodes() const { return static_cast<int>(m_nodes.size()); }

 private:
  struct Node {
    Eigen::Vector3d lower, upper;
    int first = 0, count = 0;  // leaf: triangles m_order[first, first + count)
    int left = -1, right = -1; // inner: children, both after the node in m_nodes
  };
  int build(int first, int count);
  /// The box of triangles m_order[first, first + count).
  void fit_leaf(Node& node) const;
  void visit_triangle(int t, const Eigen::Vector3d& x, ClosestTriangle& best) const;

  Vertices m_vertices;
  Triangles m_triangles;
  std::vector<int> m_order;
  std::vector<Eigen::Vector3d> m_centroids;
  std::vector<Node> m_nodes;
};

}  // namespace myofem::contact
