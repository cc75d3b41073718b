#include "contact/deformed_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "contact/mesh_distance.hpp"

namespace myofem::contact {

DeformedBoundary::DeformedBoundary(const std::vector<fem::BoundaryFace>& faces,
                                   const Eigen::Ref<const Eigen::VectorXd>& rest_positions)
    : m_num_faces(static_cast<int>(faces.size())) {
  if (faces.empty()) throw std::invalid_argument("the body has no boundary faces");
  const std::vector<int> corners = fem::boundary_triangles(faces);
  m_nodes = corners;
  std::sort(m_nodes.begin(), m_nodes.end());
  m_nodes.erase(std::unique(m_nodes.begin(), m_nodes.end()), m_nodes.end());
  auto vertex_of = [&](int node) {
    return static_cast<int>(std::lower_bound(m_nodes.begin(), m_nodes.end(), node) - m_nodes.begin());
  };
  m_triangles.resize(static_cast<int>(corners.size()) / 3, 3);
  for (int t = 0; t < m_triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) m_triangles(t, k) = vertex_of(corners[3 * t + k]);

  m_vertices.resize(static_cast<int>(m_nodes.size()), 3);
  for (int v = 0; v < m_vertices.rows(); ++v) m_vertices.row(v) = rest_positions.segment<3>(3 * m_nodes[v]).transpose();
  if (signed_volume(m_vertices, m_triangles) < 0.0) m_triangles.col(1).swap(m_triangles.col(2));
  m_normals = std::make_unique<PseudoNormals>(m_triangles, edge_neighbours(m_triangles));
  m_normals->update(m_vertices, m_triangles);
  m_bvh = std::make_unique<TriangleBvh>(m_vertices, m_triangles);
}

void DeformedBoundary::refit(const Eigen::Ref<const Eigen::VectorXd>& positions) {
  for (int v = 0; v < m_vertices.rows(); ++v) m_vertices.row(v) = positions.segment<3>(3 * m_nodes[v]).transpose();
  m_normals->update(m_vertices, m_triangles);
  m_bvh->refit(m_vertices);
}

DeformedBoundary::Hit DeformedBoundary::hit_of(const ClosestTriangle& found, const Eigen::Vector3d& x) const {
  Hit hit;
  hit.triangle = found.triangle;
  hit.closest = found.closest;
  for (int k = 0; k < 3; ++k) hit.nodes[k] = m_nodes[m_triangles(found.triangle, k)];
  const Eigen::Vector3d& pseudo_normal = m_normals->of(found.triangle, found.closest.feature, m_triangles);
  const Eigen::Vector3d offset = x - found.closest.point;
  if (found.closest.feature == TriangleFeature::face)
    hit.distance = pseudo_normal.dot(offset);
  else
    hit.distance = offset.dot(pseudo_normal) < 0.0 ? -offset.norm() : offset.norm();
  return hit;
}

DeformedBoundary::Hit DeformedBoundary::closest(const Eigen::Vector3d& x) const { return hit_of(m_bvh->closest(x), x); }

void DeformedBoundary::within(const Eigen::Vector3d& x, double radius, std::vector<Hit>& out) const {
  m_bvh->within(x, radius, m_found);
  out.clear();
  for (const ClosestTriangle& found : m_found) out.push_back(hit_of(found, x));
}

bool DeformedBoundary::may_reach(const Eigen::Vector3d& x, double radius, double reach) const {
  const Eigen::Vector3d below = (m_bvh->lower() - x).cwiseMax(0.0), above = (x - m_bvh->upper()).cwiseMax(0.0);
  const double gap = radius + reach;
  return below.squaredNorm() + above.squaredNorm() < gap * gap || (below.isZero() && above.isZero());
}

double DeformedBoundary::box_gap(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d below = (m_bvh->lower() - x).cwiseMax(0.0), above = (x - m_bvh->upper()).cwiseMax(0.0);
  return std::sqrt(below.squaredNorm() + above.squaredNorm());
}

PointTriangleDistance DeformedBoundary::distance(const Eigen::Vector3d& x, const Hit& hit, bool with_hessian) const {
  const int t = hit.triangle;
  return point_triangle_distance(x, m_vertices.row(m_triangles(t, 0)).transpose(),
                                 m_vertices.row(m_triangles(t, 1)).transpose(),
                                 m_vertices.row(m_triangles(t, 2)).transpose(), hit.closest,
                                 m_normals->of(t, hit.closest.feature, m_triangles), with_hessian);
}

}  // namespace myofem::contact
