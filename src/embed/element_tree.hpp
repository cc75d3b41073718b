#pragma once
/// @file element_tree.hpp
/// Bounding boxes of curved 20-node elements and an axis-aligned bounding-box
/// (AABB) tree over them, for finding the elements that may contain a point
/// and the element nearest to it.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <vector>

#include "fem/hex20.hpp"

namespace myofem::embed {

/// A box that contains the whole element, bulging quadratic edges and faces
/// included. The serendipity map lies in the triquadratic space, so it is
/// sampled at the 27 triquadratic nodes and converted to its Bernstein control
/// points, whose convex hull contains the element; the box of those points is
/// then grown by `relative_padding` times its diagonal (default 1e-6) so that
/// points on a face, found within the inside slack, fall in it too.
/// @param[in] coords 20 x 3 nodal coordinates, cm
/// @return the box, cm
Eigen::AlignedBox3d element_bounds(const fem::hex20::NodeCoords& coords,
                                   double relative_padding = 1e-6);

/// A static AABB tree over a set of boxes (one per element). Leaves hold a few
/// elements; inner nodes split at the median of the box centres along their
/// longest axis. Queries are read-only, so one tree may serve several threads.
class ElementTree {
 public:
  ElementTree() = default;

  /// Builds the tree over `boxes` (copied); element e is boxes[e].
  /// @param[in] boxes #elements boxes, cm
  explicit ElementTree(std::vector<Eigen::AlignedBox3d> boxes);

  int num_elements() const { return static_cast<int>(m_boxes.size()); }
  const Eigen::AlignedBox3d& box(int element) const { return m_boxes[element]; }

  /// The elements whose box contains `point`, in ascending order.
  /// @param[in] point query point, cm
  /// @param[out] elements cleared, then filled
  void elements_containing(const Eigen::Vector3d& point, std::vector<int>& elements) const;

  /// The element nearest to `point` in the caller's measure, found best-first
  /// by branch and bound: boxes are visited by increasing distance and pruned
  /// once farther than the best element so far. `distance(e)` must never be
  /// below the distance from `point` to box(e) (true for any distance to a
  /// point of element e). Ties go to the lower element index.
  /// @param[in] point query point, cm
  /// @param[in] distance distance from `point` to element e, cm
  /// @param[out] best_distance distance to the nearest element, cm (infinity
  ///   when the tree is empty)
  /// @return the nearest element, or -1 when the tree is empty
  int nearest_element(const Eigen::Vector3d& point, const std::function<double(int)>& distance,
                      double& best_distance) const;

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    int first_child = -1;  ///< index of the left child; the right one follows; -1 for a leaf
    int begin = 0;         ///< leaf: range [begin, end) of m_order
    int end = 0;
  };

  void build(int node, int begin, int end);

  std::vector<Eigen::AlignedBox3d> m_boxes;  ///< #elements boxes, cm
  std::vector<int> m_order;                  ///< element indices, grouped by leaf
  std::vector<Node> m_nodes;                 ///< m_nodes[0] is the root
};

}  // namespace myofem::embed
