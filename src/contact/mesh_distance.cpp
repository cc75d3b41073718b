#include "contact/mesh_distance.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "contact/point_distance.hpp"

namespace myofem::contact {

namespace {

/// For each directed edge (a, b), the triangles running along it.
std::map<std::pair<int, int>, std::vector<int>> directed_edges(const Triangles& triangles) {
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (int t = 0; t < triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) edges[{triangles(t, k), triangles(t, (k + 1) % 3)}].push_back(t);
  return edges;
}

double signed_volume(const Vertices& v, const Triangles& triangles) {
  double volume = 0.0;
  for (int t = 0; t < triangles.rows(); ++t)
    volume += v.row(triangles(t, 0)).dot(v.row(triangles(t, 1)).cross(v.row(triangles(t, 2)))) / 6.0;
  return volume;
}

}  // namespace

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

  const int num_triangles = static_cast<int>(m_triangles.rows());
  m_face_normals.resize(num_triangles);
  m_corner_normals.assign(m_vertices.rows(), Eigen::Vector3d::Zero());
  for (int t = 0; t < num_triangles; ++t) {
    Eigen::Vector3d corner[3];
    for (int k = 0; k < 3; ++k) corner[k] = m_vertices.row(m_triangles(t, k)).transpose();
    const Eigen::Vector3d cross = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
    m_face_normals[t] = cross.norm() > 0.0 ? Eigen::Vector3d(cross.normalized()) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e1 = corner[(k + 1) % 3] - corner[k], e2 = corner[(k + 2) % 3] - corner[k];
      const double denominator = e1.norm() * e2.norm();
      if (denominator <= 0.0) continue;
      const double angle = std::acos(std::clamp(e1.dot(e2) / denominator, -1.0, 1.0));
      m_corner_normals[m_triangles(t, k)] += angle * m_face_normals[t];
    }
  }
  // an edge's pseudo-normal: the sum of its two faces' normals
  const auto edges = directed_edges(m_triangles);
  m_edge_normals.resize(3 * num_triangles);
  for (int t = 0; t < num_triangles; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = m_triangles(t, k), b = m_triangles(t, (k + 1) % 3);
      const int other = edges.at({b, a}).front();
      m_edge_normals[3 * t + k] = m_face_normals[t] + m_face_normals[other];
    }
  m_bvh = std::make_unique<TriangleBvh>(m_vertices, m_triangles);
}

DistanceSample MeshDistance::evaluate(const Eigen::Vector3d& x) const {
  const ClosestTriangle hit = m_bvh->closest(x);
  const int t = hit.triangle;
  const Eigen::Vector3d q = hit.closest.point;
  Eigen::Vector3d pseudo_normal, axis = Eigen::Vector3d::Zero();
  bool on_face = false;
  switch (hit.closest.feature) {
    case TriangleFeature::face:
      pseudo_normal = m_face_normals[t];
      on_face = true;
      break;
    case TriangleFeature::edge0:
    case TriangleFeature::edge1:
    case TriangleFeature::edge2: {
      const int k = static_cast<int>(hit.closest.feature) - static_cast<int>(TriangleFeature::edge0);
      pseudo_normal = m_edge_normals[3 * t + k];
      axis = (m_vertices.row(m_triangles(t, (k + 1) % 3)) - m_vertices.row(m_triangles(t, k))).transpose().normalized();
      break;
    }
    default: {
      const int k = static_cast<int>(hit.closest.feature) - static_cast<int>(TriangleFeature::corner0);
      pseudo_normal = m_corner_normals[m_triangles(t, k)];
      break;
    }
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
