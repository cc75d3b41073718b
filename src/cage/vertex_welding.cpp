#include "cage/vertex_welding.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace myofem::cage {

namespace {

struct CellHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (std::int64_t k : c) {
      h ^= static_cast<std::uint64_t>(k);
      h *= 0x100000001b3ULL;
    }
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

WeldedSurface weld_vertices(const embed::SurfaceVertices& vertices, const embed::SurfaceTriangles& triangles,
                            double tolerance) {
  const int n = static_cast<int>(vertices.rows());
  std::vector<int> representative(n);
  std::vector<int> kept;  // input rows of the welded vertices
  kept.reserve(n);
  WeldedSurface out;

  if (tolerance > 0.0) {
    // cells of the tolerance's size: a match lies in one of the 27 around
    std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, CellHash> cells;
    cells.reserve(static_cast<std::size_t>(n));
    const double tolerance_squared = tolerance * tolerance;
    for (int v = 0; v < n; ++v) {
      const Eigen::Vector3d p = vertices.row(v).transpose();
      std::array<std::int64_t, 3> cell;
      for (int d = 0; d < 3; ++d) cell[d] = static_cast<std::int64_t>(std::floor(p[d] / tolerance));
      int match = -1;
      for (int dx = -1; dx <= 1 && match < 0; ++dx)
        for (int dy = -1; dy <= 1 && match < 0; ++dy)
          for (int dz = -1; dz <= 1 && match < 0; ++dz) {
            const auto found = cells.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
            if (found == cells.end()) continue;
            for (int w : found->second)
              if ((vertices.row(kept[w]).transpose() - p).squaredNorm() <= tolerance_squared) {
                match = w;
                break;
              }
          }
      if (match >= 0) {
        representative[v] = match;
        ++out.num_merged_vertices;
      } else {
        representative[v] = static_cast<int>(kept.size());
        cells[cell].push_back(representative[v]);
        kept.push_back(v);
      }
    }
  } else {
    // exact positions: sort and group
    std::vector<int> order(n);
    for (int v = 0; v < n; ++v) order[v] = v;
    const auto less = [&](int a, int b) {
      for (int d = 0; d < 3; ++d)
        if (vertices(a, d) != vertices(b, d)) return vertices(a, d) < vertices(b, d);
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    std::vector<int> first_of(n);
    for (int i = 0; i < n; ++i) {
      const bool same = i > 0 && (vertices.row(order[i]).array() == vertices.row(order[i - 1]).array()).all();
      first_of[order[i]] = same ? first_of[order[i - 1]] : order[i];
    }
    std::vector<int> index_of(n, -1);
    for (int v = 0; v < n; ++v) {
      const int head = first_of[v];
      if (index_of[head] < 0) {
        index_of[head] = static_cast<int>(kept.size());
        kept.push_back(head);
      } else {
        ++out.num_merged_vertices;
      }
      representative[v] = index_of[head];
    }
  }

  out.vertices.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t w = 0; w < kept.size(); ++w) out.vertices.row(static_cast<Eigen::Index>(w)) = vertices.row(kept[w]);

  // triangles: drop collapsed ones and repeats of the same vertex triple
  std::vector<std::array<int, 3>> faces;
  faces.reserve(static_cast<std::size_t>(triangles.rows()));
  std::vector<std::pair<std::array<int, 3>, int>> sorted_keys;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t) {
    const std::array<int, 3> f{representative[triangles(t, 0)], representative[triangles(t, 1)],
                               representative[triangles(t, 2)]};
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      ++out.num_dropped_triangles;
      continue;
    }
    std::array<int, 3> key = f;
    std::sort(key.begin(), key.end());
    sorted_keys.emplace_back(key, static_cast<int>(faces.size()));
    faces.push_back(f);
  }
  std::sort(sorted_keys.begin(), sorted_keys.end());
  std::vector<char> keep(faces.size(), 1);
  for (std::size_t i = 1; i < sorted_keys.size(); ++i)
    if (sorted_keys[i].first == sorted_keys[i - 1].first) {
      keep[static_cast<std::size_t>(sorted_keys[i].second)] = 0;
      ++out.num_dropped_triangles;
    }
  int num_kept = 0;
  for (char k : keep) num_kept += k;
  out.triangles.resize(num_kept, 3);
  int row = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (keep[f]) {
      out.triangles.row(row++) << faces[f][0], faces[f][1], faces[f][2];
    }
  return out;
}

}  // namespace myofem::cage
