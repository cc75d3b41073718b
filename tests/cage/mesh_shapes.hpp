#pragma once
// Small closed and open triangle meshes for the cage's unit tests.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "embed/surface_mesh.hpp"

namespace myofem::testing {

/// A unit icosphere subdivided `levels` times, outward, radius r, centre c.
inline embed::TriangleMesh icosphere(int levels = 2, double radius = 1.0,
                                     const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                       {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                                       {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    const auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto found = mid.find(key);
      if (found != mid.end()) return found->second;
      v.push_back((v[a] + v[b]).normalized());
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& tri : f) {
      const int a = middle(tri[0], tri[1]), b = middle(tri[1], tri[2]), c = middle(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f = next;
  }
  embed::TriangleMesh mesh;
  mesh.vertices.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) mesh.vertices.row(static_cast<Eigen::Index>(i)) = (centre + radius * v[i]).transpose();
  mesh.triangles.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i) mesh.triangles.row(static_cast<Eigen::Index>(i)) << f[i][0], f[i][1], f[i][2];
  return mesh;
}

/// A flat n x n grid of squares in the z = 0 plane, [0, 1]^2: a sheet.
inline embed::TriangleMesh sheet(int n = 6) {
  embed::TriangleMesh mesh;
  mesh.vertices.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) mesh.vertices.row(i + (n + 1) * j) << double(i) / n, double(j) / n, 0.0;
  mesh.triangles.resize(2 * n * n, 3);
  int row = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = i + (n + 1) * j, b = a + 1, c = a + n + 2, d = a + n + 1;
      mesh.triangles.row(row++) << a, b, c;
      mesh.triangles.row(row++) << a, c, d;
    }
  return mesh;
}

/// The mesh without triangle `t`.
inline embed::TriangleMesh without_triangle(const embed::TriangleMesh& mesh, int t) {
  embed::TriangleMesh out = mesh;
  out.triangles.resize(mesh.num_triangles() - 1, 3);
  for (int i = 0, row = 0; i < mesh.num_triangles(); ++i)
    if (i != t) out.triangles.row(row++) = mesh.triangles.row(i);
  return out;
}

/// The mesh moved by x -> R x + offset.
inline embed::TriangleMesh transformed(const embed::TriangleMesh& mesh, const Eigen::Matrix3d& rotation,
                                       const Eigen::Vector3d& offset, double scale = 1.0) {
  embed::TriangleMesh out = mesh;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    out.vertices.row(v) = (scale * (rotation * mesh.vertices.row(v).transpose()) + offset).transpose();
  return out;
}

}  // namespace myofem::testing
