#include "contact/triangle_bvh.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace myofem::contact {

namespace {

constexpr int leaf_size = 4;

double box_squared_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) {
  const Eigen::Vector3d below = (lower - x).cwiseMax(0.0), above = (x - upper).cwiseMax(0.0);
  return below.squaredNorm() + above.squaredNorm();
}

}  // namespace

TriangleBvh::TriangleBvh(Vertices vertices, Triangles triangles)
    : m_vertices(std::move(vertices)), m_triangles(std::move(triangles)) {
  const int n = static_cast<int>(m_triangles.rows());
  if (n == 0) throw std::invalid_argument("TriangleBvh: the mesh has no triangles");
  m_order.resize(n);
  std::iota(m_order.begin(), m_order.end(), 0);
  m_centroids.resize(n);
  for (int t = 0; t < n; ++t)
    m_centroids[t] = (m_vertices.row(m_triangles(t, 0)) + m_vertices.row(m_triangles(t, 1)) +
                      m_vertices.row(m_triangles(t, 2))).transpose() / 3.0;
  m_nodes.reserve(2 * (n / leaf_size + 1));
  build(0, n);
}

void TriangleBvh::fit_leaf(Node& node) const {
  node.lower = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  node.upper = -node.lower;
  for (int i = node.first; i < node.first + node.count; ++i)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d v = m_vertices.row(m_triangles(m_order[i], k)).transpose();
      node.lower = node.lower.cwiseMin(v);
      node.upper = node.upper.cwiseMax(v);
    }
}

int TriangleBvh::build(int first, int count) {
  const int index = static_cast<int>(m_nodes.size());
  m_nodes.emplace_back();
  m_nodes[index].first = first;
  m_nodes[index].count = count;
  fit_leaf(m_nodes[index]);
  const Eigen::Vector3d lower = m_nodes[index].lower, upper = m_nodes[index].upper;
  if (count <= leaf_size) return index;
  // split at the median centroid along the box's longest side
  int axis = 0;
  (upper - lower).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(m_order.begin() + first, m_order.begin() + first + half, m_order.begin() + first + count,
                   [&](int a, int b) {
                     return m_centroids[a][axis] < m_centroids[b][axis] ||
                            (m_centroids[a][axis] == m_centroids[b][axis] && a < b);
                   });
  const int left = build(first, half);
  const int right = build(first + half, count - half);
  m_nodes[index].left = left;
  m_nodes[index].right = right;
  return index;
}

void TriangleBvh::refit(const Vertices& vertices) {
  if (vertices.rows() != m_vertices.rows())
    throw std::invalid_argument("TriangleBvh::refit: " + std::to_string(vertices.rows()) + " vertices for a tree of " +
                                std::to_string(m_vertices.rows()));
  m_vertices = vertices;
  // children come after their parent (pre-order), so a backward sweep sees
  // both children's new boxes before the parent's
  for (auto node = m_nodes.rbegin(); node != m_nodes.rend(); ++node) {
    if (node->left < 0) {
      fit_leaf(*node);
      continue;
    }
    const Node &left = m_nodes[node->left], &right = m_nodes[node->right];
    node->lower = left.lower.cwiseMin(right.lower);
    node->upper = left.upper.cwiseMax(right.upper);
  }
}

void TriangleBvh::visit_triangle(int t, const Eigen::Vector3d& x, ClosestTriangle& best) const {
  const TrianglePoint p = closest_point_on_triangle(x, m_vertices.row(m_triangles(t, 0)).transpose(),
                                                    m_vertices.row(m_triangles(t, 1)).transpose(),
                                                    m_vertices.row(m_triangles(t, 2)).transpose());
  const double d2 = (x - p.point).squaredNorm();
  // ties go to the lower index so the answer does not depend on the tree
  if (best.triangle < 0 || d2 < best.squared_distance || (d2 == best.squared_distance && t < best.triangle)) {
    best.triangle = t;
    best.closest = p;
    best.squared_distance = d2;
  }
}

ClosestTriangle TriangleBvh::closest(const Eigen::Vector3d& x) const {
  ClosestTriangle best;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = m_nodes[stack[--top]];
    if (best.triangle >= 0 && box_squared_distance(x, node.lower, node.upper) > best.squared_distance) continue;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) visit_triangle(m_order[i], x, best);
      continue;
    }
    // the nearer child last on the stack, so it is searched first
    const double dl = box_squared_distance(x, m_nodes[node.left].lower, m_nodes[node.left].upper);
    const double dr = box_squared_distance(x, m_nodes[node.right].lower, m_nodes[node.right].upper);
    if (dl <= dr) {
      stack[top++] = node.right;
      stack[top++] = node.left;
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  return best;
}

void TriangleBvh::within(const Eigen::Vector3d& x, double radius, std::vector<ClosestTriangle>& out) const {
  out.clear();
  const double radius2 = radius * radius;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = m_nodes[stack[--top]];
    if (box_squared_distance(x, node.lower, node.upper) > radius2) continue;
    if (node.left >= 0) {
      stack[top++] = node.right;
      stack[top++] = node.left;
      continue;
    }
    for (int i = node.first; i < node.first + node.count; ++i) {
      ClosestTriangle candidate;
      visit_triangle(m_order[i], x, candidate);
      if (candidate.squared_distance <= radius2) out.push_back(candidate);
    }
  }
  std::sort(out.begin(), out.end(), [](const ClosestTriangle& a, const ClosestTriangle& b) { return a.triangle < b.triangle; });
}

ClosestTriangle TriangleBvh::closest_brute_force(const Eigen::Vector3d& x) const {
  ClosestTriangle best;
  for (int t = 0; t < static_cast<int>(m_triangles.rows()); ++t) visit_triangle(t, x, best);
  return best;
}

}  // namespace myofem::contact
