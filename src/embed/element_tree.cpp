#include "embed/element_tree.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace myofem::embed {

namespace {

// elements per leaf; small leaves keep the candidate lists short
constexpr int max_leaf_size = 4;

// natural coordinate of the triquadratic sample point with index 0, 1, 2
constexpr std::array<double, 3> sample_coordinate = {-1.0, 0.0, 1.0};

}  // namespace

Eigen::AlignedBox3d element_bounds(const fem::hex20::NodeCoords& coords, double relative_padding) {
  // the element at the 27 triquadratic nodes (a, b, c each in {-1, 0, 1})
  std::array<Eigen::Vector3d, 27> points;
  auto at = [&points](int a, int b, int c) -> Eigen::Vector3d& { return points[a + 3 * (b + 3 * c)]; };
  fem::hex20::ShapeValues values;
  for (int c = 0; c < 3; ++c)
    for (int b = 0; b < 3; ++b)
      for (int a = 0; a < 3; ++a) {
        const Eigen::Vector3d xi(sample_coordinate[a], sample_coordinate[b], sample_coordinate[c]);
        fem::hex20::shape_functions(xi, values);
        at(a, b, c) = coords.transpose() * values;
      }

  // Lagrange values (p0, p1, p2) on [-1, 1] to Bernstein control points: the
  // middle one becomes 2 p1 - (p0 + p2) / 2; applied along each direction
  for (int direction = 0; direction < 3; ++direction)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        auto node = [&](int i) -> Eigen::Vector3d& {
          if (direction == 0) return at(i, j, k);
          if (direction == 1) return at(j, i, k);
          return at(j, k, i);
        };
        node(1) = 2.0 * node(1) - 0.5 * (node(0) + node(2));
      }

  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  const double padding = relative_padding * box.diagonal().norm();
  box.min().array() -= padding;
  box.max().array() += padding;
  return box;
}

ElementTree::ElementTree(std::vector<Eigen::AlignedBox3d> boxes) : m_boxes(std::move(boxes)) {
  m_order.resize(m_boxes.size());
  for (std::size_t e = 0; e < m_boxes.size(); ++e) m_order[e] = static_cast<int>(e);
  if (m_boxes.empty()) return;
  m_nodes.reserve(2 * m_boxes.size() / max_leaf_size + 2);
  m_nodes.emplace_back();
  build(0, 0, static_cast<int>(m_order.size()));
}

void ElementTree::build(int node, int begin, int end) {
  Eigen::AlignedBox3d box;
  Eigen::AlignedBox3d centres;
  for (int i = begin; i < end; ++i) {
    box.extend(m_boxes[m_order[i]]);
    centres.extend(m_boxes[m_order[i]].center());
  }
  m_nodes[node].box = box;
  m_nodes[node].begin = begin;
  m_nodes[node].end = end;
  if (end - begin <= max_leaf_size) return;

  // split at the median centre along the longest axis (ties by element index,
  // so the tree does not depend on the sort's tie-breaking)
  Eigen::Index axis = 0;
  centres.sizes().maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  std::nth_element(m_order.begin() + begin, m_order.begin() + middle, m_order.begin() + end,
                   [&](int a, int b) {
                     const double ca = m_boxes[a].center()[axis];
                     const double cb = m_boxes[b].center()[axis];
                     return ca < cb || (ca == cb && a < b);
                   });

  // the two children sit next to each other
  const int left = static_cast<int>(m_nodes.size());
  m_nodes[node].first_child = left;
  m_nodes.emplace_back();
  m_nodes.emplace_back();
  build(left, begin, middle);
  build(left + 1, middle, end);
}

void ElementTree::elements_containing(const Eigen::Vector3d& point,
                                      std::vector<int>& elements) const {
  elements.clear();
  if (m_nodes.empty()) return;
  // depth-first with an explicit stack
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& node = m_nodes[stack.back()];
    stack.pop_back();
    if (!node.box.contains(point)) continue;
    if (node.first_child >= 0) {
      stack.push_back(node.first_child);
      stack.push_back(node.first_child + 1);
      continue;
    }
    for (int i = node.begin; i < node.end; ++i)
      if (m_boxes[m_order[i]].contains(point)) elements.push_back(m_order[i]);
  }
  std::sort(elements.begin(), elements.end());
}

int ElementTree::nearest_element(const Eigen::Vector3d& point,
                                 const std::function<double(int)>& distance,
                                 double& best_distance) const {
  best_distance = std::numeric_limits<double>::infinity();
  int best = -1;
  if (m_nodes.empty()) return best;

  // best-first over nodes, keyed by the distance from the point to their box
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  queue.emplace(std::sqrt(m_nodes[0].box.squaredExteriorDistance(point)), 0);
  while (!queue.empty()) {
    const auto [box_distance, index] = queue.top();
    queue.pop();
    if (box_distance > best_distance) break;
    const Node& node = m_nodes[index];
    if (node.first_child >= 0) {
      for (int child = node.first_child; child <= node.first_child + 1; ++child) {
        const double d = std::sqrt(m_nodes[child].box.squaredExteriorDistance(point));
        if (d <= best_distance) queue.emplace(d, child);
      }
      continue;
    }
    for (int i = node.begin; i < node.end; ++i) {
      const int element = m_order[i];
      if (std::sqrt(m_boxes[element].squaredExteriorDistance(point)) > best_distance) continue;
      const double d = distance(element);
      if (d < best_distance || (d == best_distance && element < best)) {
        best_distance = d;
        best = element;
      }
    }
  }
  return best;
}

}  // namespace myofem::embed
