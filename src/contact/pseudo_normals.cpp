#include "contact/pseudo_normals.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "contact/mesh_distance.hpp"

namespace myofem::contact {

std::vector<std::array<int, 3>> edge_neighbours(const Triangles& triangles) {
  const std::string problem = closed_surface_problem(triangles);
  if (!problem.empty()) throw std::invalid_argument("the mesh is not closed: " + problem);
  std::map<std::pair<int, int>, int> along;  // directed edge -> its triangle
  for (int t = 0; t < triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) along[{triangles(t, k), triangles(t, (k + 1) % 3)}] = t;
  std::vector<std::array<int, 3>> neighbours(triangles.rows());
  for (int t = 0; t < triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) neighbours[t][k] = along.at({triangles(t, (k + 1) % 3), triangles(t, k)});
  return neighbours;
}

PseudoNormals::PseudoNormals(const Triangles& triangles, std::vector<std::array<int, 3>> neighbours)
    : m_neighbours(std::move(neighbours)), m_faces(triangles.rows()), m_edges(3 * triangles.rows()) {}

void PseudoNormals::update(const Vertices& vertices, const Triangles& triangles) {
  const int num_triangles = static_cast<int>(triangles.rows());
  m_corners.assign(vertices.rows(), Eigen::Vector3d::Zero());
  for (int t = 0; t < num_triangles; ++t) {
    Eigen::Vector3d corner[3];
    for (int k = 0; k < 3; ++k) corner[k] = vertices.row(triangles(t, k)).transpose();
    const Eigen::Vector3d cross = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
    m_faces[t] = cross.norm() > 0.0 ? Eigen::Vector3d(cross.normalized()) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e1 = corner[(k + 1) % 3] - corner[k], e2 = corner[(k + 2) % 3] - corner[k];
      const double denominator = e1.norm() * e2.norm();
      if (denominator <= 0.0) continue;
      const double angle = std::acos(std::clamp(e1.dot(e2) / denominator, -1.0, 1.0));
      m_corners[triangles(t, k)] += angle * m_faces[t];
    }
  }
  for (int t = 0; t < num_triangles; ++t)
    for (int k = 0; k < 3; ++k) m_edges[3 * t + k] = m_faces[t] + m_faces[m_neighbours[t][k]];
}

const Eigen::Vector3d& PseudoNormals::of(int t, TriangleFeature feature, const Triangles& triangles) const {
  switch (feature) {
    case TriangleFeature::face:
      return m_faces[t];
    case TriangleFeature::edge0:
    case TriangleFeature::edge1:
    case TriangleFeature::edge2:
      return m_edges[3 * t + (static_cast<int>(feature) - static_cast<int>(TriangleFeature::edge0))];
    default:
      return m_corners[triangles(t, static_cast<int>(feature) - static_cast<int>(TriangleFeature::corner0))];
  }
}

}  // namespace myofem::contact
