#include "cage/surface_holes.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <map>
#include <utility>

namespace myofem::cage {

std::vector<Hole> find_holes(const embed::SurfaceVertices& vertices, const embed::SurfaceTriangles& triangles) {
  // count every undirected edge; remember the direction of single ones
  const auto n = static_cast<std::uint64_t>(vertices.rows());
  std::vector<std::pair<std::uint64_t, std::pair<int, int>>> edges;
  edges.reserve(3 * static_cast<std::size_t>(triangles.rows()));
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(t, k), b = triangles(t, (k + 1) % 3);
      const std::uint64_t key = static_cast<std::uint64_t>(std::min(a, b)) * n + static_cast<std::uint64_t>(std::max(a, b));
      edges.push_back({key, {a, b}});
    }
  std::sort(edges.begin(), edges.end());
  std::multimap<int, int> next;  // boundary edge a -> b
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].first == edges[i].first) ++j;
    if (j - i == 1) next.insert(edges[i].second);
    i = j;
  }

  std::vector<Hole> holes;
  while (!next.empty()) {
    Hole hole;
    auto edge = next.begin();
    const int start = edge->first;
    int at = start;
    while (true) {
      hole.loop.push_back(at);
      const int to = edge->second;
      next.erase(edge);
      at = to;
      if (at == start) break;
      edge = next.find(at);
      if (edge == next.end()) break;  // an open chain (non-manifold boundary): close it as it is
    }
    hole.centroid.setZero();
    for (int v : hole.loop) hole.centroid += vertices.row(v).transpose();
    hole.centroid /= static_cast<double>(hole.loop.size());
    const std::size_t m = hole.loop.size();
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector3d p = vertices.row(hole.loop[i]).transpose() - hole.centroid;
      const Eigen::Vector3d q = vertices.row(hole.loop[(i + 1) % m]).transpose() - hole.centroid;
      hole.area += 0.5 * p.cross(q).norm();
      for (std::size_t k = i + 1; k < m; ++k)
        hole.diameter = std::max(hole.diameter, (vertices.row(hole.loop[i]) - vertices.row(hole.loop[k])).norm());
    }
    holes.push_back(std::move(hole));
  }
  return holes;
}

embed::SurfaceTriangles close_holes(embed::SurfaceVertices& vertices, const std::vector<Hole>& holes) {
  Eigen::Index num_fans = 0;
  for (const Hole& h : holes) num_fans += static_cast<Eigen::Index>(h.loop.size());
  embed::SurfaceTriangles fans(num_fans, 3);
  const Eigen::Index first_apex = vertices.rows();
  vertices.conservativeResize(first_apex + static_cast<Eigen::Index>(holes.size()), 3);
  Eigen::Index row = 0;
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const int apex = static_cast<int>(first_apex + static_cast<Eigen::Index>(h));
    vertices.row(apex) = holes[h].centroid.transpose();
    const std::vector<int>& loop = holes[h].loop;
    // the surface runs a boundary edge a -> b; the fan runs it b -> a
    for (std::size_t i = 0; i < loop.size(); ++i) fans.row(row++) << loop[(i + 1) % loop.size()], loop[i], apex;
  }
  return fans;
}

}  // namespace myofem::cage
