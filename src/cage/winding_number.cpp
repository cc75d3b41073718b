#include "cage/winding_number.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace myofem::cage {

namespace {

constexpr int leaf_size = 8;
constexpr double inverse_four_pi = 0.25 / M_PI;

}  // namespace

double triangle_winding_number(const Eigen::Vector3d& point, const Eigen::Vector3d& a,
                               const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d pa = a - point, pb = b - point, pc = c - point;
  const double la = pa.norm(), lb = pb.norm(), lc = pc.norm();
  const double determinant = pa.dot(pb.cross(pc));
  const double denominator = la * lb * lc + pa.dot(pb) * lc + pa.dot(pc) * lb + pb.dot(pc) * la;
  // on the triangle's plane (determinant 0) the solid angle is 0 (or +-2 pi on
  // the triangle itself, where the winding number jumps anyway)
  return 2.0 * std::atan2(determinant, denominator) * inverse_four_pi;
}

WindingNumber::WindingNumber(const embed::SurfaceVertices& vertices, const embed::SurfaceTriangles& triangles,
                             double accuracy)
    : m_accuracy_squared(accuracy * accuracy) {
  if (!(accuracy > 1.0)) throw std::invalid_argument("WindingNumber: accuracy must be > 1");
  const int n = static_cast<int>(triangles.rows());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::vector<Eigen::Vector3d> centroids(n);
  m_corners.resize(n);
  for (int t = 0; t < n; ++t) {
    m_corners[t] = {vertices.row(triangles(t, 0)).transpose(), vertices.row(triangles(t, 1)).transpose(),
                    vertices.row(triangles(t, 2)).transpose()};
    centroids[t] = (m_corners[t].a + m_corners[t].b + m_corners[t].c) / 3.0;
  }
  if (n > 0) {
    m_clusters.reserve(2 * (n / leaf_size + 1));
    build(order, centroids, 0, n);
  }
  // store the triangles in tree order, so a leaf reads a contiguous range
  std::vector<Corners> sorted(n);
  for (int i = 0; i < n; ++i) sorted[i] = m_corners[order[i]];
  m_corners = std::move(sorted);
}

int WindingNumber::build(std::vector<int>& order, std::vector<Eigen::Vector3d>& centroids, int first, int count) {
  const int index = static_cast<int>(m_clusters.size());
  m_clusters.emplace_back();

  // the dipole: area vector and area centroid
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero(), weighted = Eigen::Vector3d::Zero();
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(INFINITY), upper = -lower;
  double area = 0.0;
  for (int i = first; i < first + count; ++i) {
    const Corners& t = m_corners[order[i]];
    const Eigen::Vector3d n = 0.5 * (t.b - t.a).cross(t.c - t.a);
    area_vector += n;
    area += n.norm();
    weighted += n.norm() * centroids[order[i]];
    for (const Eigen::Vector3d* p : {&t.a, &t.b, &t.c}) {
      lower = lower.cwiseMin(*p);
      upper = upper.cwiseMax(*p);
    }
  }
  const Eigen::Vector3d centre = area > 0.0 ? Eigen::Vector3d(weighted / area) : Eigen::Vector3d(0.5 * (lower + upper));
  double radius_squared = 0.0;
  Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  for (int i = first; i < first + count; ++i) {
    const Corners& t = m_corners[order[i]];
    for (const Eigen::Vector3d* p : {&t.a, &t.b, &t.c})
      radius_squared = std::max(radius_squared, (*p - centre).squaredNorm());
    moment += (0.5 * (t.b - t.a).cross(t.c - t.a)) * (centroids[order[i]] - centre).transpose();
  }
  m_clusters[index].moment = moment;
  m_clusters[index].centre = centre;
  m_clusters[index].area_vector = area_vector;
  m_clusters[index].radius_squared = radius_squared;
  if (count <= leaf_size) {
    m_clusters[index].first = first;
    m_clusters[index].count = count;
    return index;
  }

  // split at the median centroid along the box's longest side
  int axis = 0;
  (upper - lower).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order.begin() + first, order.begin() + first + half, order.begin() + first + count,
                   [&](int a, int b) {
                     return centroids[a][axis] < centroids[b][axis] ||
                            (centroids[a][axis] == centroids[b][axis] && a < b);
                   });
  const int left = build(order, centroids, first, half);
  const int right = build(order, centroids, first + half, count - half);
  m_clusters[index].left = left;
  m_clusters[index].right = right;
  return index;
}

double WindingNumber::operator()(const Eigen::Vector3d& point) const {
  if (m_clusters.empty()) return 0.0;
  double sum = 0.0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Cluster& cluster = m_clusters[stack[--top]];
    const Eigen::Vector3d offset = cluster.centre - point;
    const double distance_squared = offset.squaredNorm();
    if (distance_squared > m_accuracy_squared * cluster.radius_squared) {
      // far: the cluster's expansion, its dipole and its first moments
      const double inverse_cube = 1.0 / (distance_squared * std::sqrt(distance_squared));
      sum += inverse_four_pi * inverse_cube *
             (offset.dot(cluster.area_vector) + cluster.moment.trace() -
              3.0 * offset.dot(cluster.moment * offset) / distance_squared);
    } else if (cluster.left < 0) {
      for (int t = cluster.first; t < cluster.first + cluster.count; ++t)
        sum += triangle_winding_number(point, m_corners[t].a, m_corners[t].b, m_corners[t].c);
    } else {
      stack[top++] = cluster.right;
      stack[top++] = cluster.left;
    }
  }
  return sum;
}

double WindingNumber::exact(const Eigen::Vector3d& point) const {
  double sum = 0.0;
  for (const Corners& t : m_corners) sum += triangle_winding_number(point, t.a, t.b, t.c);
  return sum;
}

}  // namespace myofem::cage
