#include "contact/mesh_distance.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "contact/point_distance.hpp"
#include "contact/pseudo_normals.hpp"

namespace myofem::contact {

namespace {

/// For each directed edge (a, b), the triangles running along it.
std::map<std::pair<int, int>, std::vector<int>> directed_edges(const Triangles& triangles) {
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (int t = 0; t < triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) edges[{triangles(t, k), triangles(t, (k + 1) % 3)}].push_back(t);
  return edges;
}

}  // namespace

double signed_volume(const Vertices& vertices, const Triangles& triangles) {
  double volume = 0.0;
  for (int t = 0; t < triangles.rows(); ++t)
    volume += vertices.row(triangles(t, 0)).dot(vertices.row(triangles(t, 1)).cross(vertices.row(triangles(t, 2)))) /
              6.0;
  return volume;
}

std::string closed_surface_problem(const Triangles& triangles) {
  const auto edges = directed_edges(triangles);
  for (const auto& [edge, users] : edges) {
    const auto reverse = edges.find({edge.second, edge.first});
    const std::string name = "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second);
    if (edge.first == edge.second) return "triangle " + std::to_string(users.front()) + " repeats a vertex";
    if (users.size() > 1)
      return name + " is used in the same direction by " + std::to_string(users.size()) +
             " triangles (not a consistently oriented, manifold surface)";
    if (reverse == edges.end()) return name + " borders only one triangle (the surface has a hole)";
  }
  return "";
}

MeshDistance::MeshDistance(const Vertices& vertices, const Triangles& triangles)
    : m_vertices(vertices), m_triangles(triangles) {
  if (m_triangles.rows() == 0) throw std::invalid_argument("the mesh has no triangles");
  const std::string problem = closed_surface_problem(m_triangles);
  if (!problem.empty()) throw std::invalid_argument("the mesh is not closed: " + problem);
  m_volume = signed_volume(m_vertices, m_triangles);
  if (m_volume < 0.0) {  // oriented inward: turn every triangle
    m_triangles.col(1).swap(m_triangles.col(2));
    m_volume = -m_volume;
  }
  if (!(m_volume > 0.0)) throw std::invalid_argument("the mesh encloses no volume");

  m_normals = std::make_unique<PseudoNormals>(m_triangles, edge_neighbours(m_triangles));
  m_normals->update(m_vertices, m_triangles);
  m_bvh = std::make_unique<TriangleBvh>(m_vertices, m_triangles);
}

DistanceSample MeshDistance::evaluate(const Eigen::Vector3d& x) const {
  const ClosestTriangle hit = m_bvh->closest(x);
  const int t = hit.triangle;
  const Eigen::Vector3d q = hit.closest.point;
  const Eigen::Vector3d& pseudo_normal = m_normals->of(t, hit.closest.feature, m_triangles);
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  bool on_face = false;
  switch (hit.closest.feature) {
    case TriangleFeature::face:
      on_face = true;
      break;
    case TriangleFeature::edge0:
    case TriangleFeature::edge1:
    case TriangleFeature::edge2: {
      const int k = static_cast<int>(hit.closest.feature) - static_cast<int>(TriangleFeature::edge0);
      axis = (m_vertices.row(m_triangles(t, (k + 1) % 3)) - m_vertices.row(m_triangles(t, k))).transpose().normalized();
      break;
    }
    default:
      break;
  }
  const double sign = (x - q).dot(pseudo_normal) < 0.0 ? -1.0 : 1.0;
  DistanceSample s;
  if (on_face) {
    // a flat face: d is linear in x, its normal constant
    s.normal = pseudo_normal;
    s.distance = pseudo_normal.dot(x - q);
    return s;
  }
  // an edge or corner: the distance to a line or point, signed
  const Eigen::Vector3d fallback = pseudo_normal.norm() > 0.0 ? Eigen::Vector3d(pseudo_normal.normalized())
                                                              : Eigen::Vector3d::UnitZ();
  s = ball_distance(x, q, 0.0, axis, fallback);
  s.distance *= sign;
  if ((x - q).norm() > 1e-12) s.normal *= sign;
  s.hessian *= sign;
  return s;
}

}  // namespace myofem::contact
