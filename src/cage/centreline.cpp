#include "cage/centreline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace myofem::cage {

Centreline::Centreline(const Eigen::Matrix<double, Eigen::Dynamic, 3>& points) : m_points(points) {
  const int n = static_cast<int>(points.rows());
  if (n < 2) throw std::invalid_argument("Centreline: needs at least two points");
  m_arc.assign(n, 0.0);
  for (int i = 1; i < n; ++i) {
    const double step = (points.row(i) - points.row(i - 1)).norm();
    if (!(step > 0.0)) throw std::invalid_argument("Centreline: two consecutive points coincide");
    m_arc[i] = m_arc[i - 1] + step;
  }
  m_tangents.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const int a = std::max(i - 1, 0), b = std::min(i + 1, n - 1);
    m_tangents.row(i) = (points.row(b) - points.row(a)).normalized();
  }
}

void Centreline::locate(double s, int& segment, double& fraction) const {
  const int n = num_points();
  if (s <= 0.0) {
    segment = 0;
    fraction = 0.0;
    return;
  }
  if (s >= length()) {
    segment = n - 2;
    fraction = 1.0;
    return;
  }
  segment = static_cast<int>(std::upper_bound(m_arc.begin(), m_arc.end(), s) - m_arc.begin()) - 1;
  segment = std::clamp(segment, 0, n - 2);
  fraction = (s - m_arc[segment]) / (m_arc[segment + 1] - m_arc[segment]);
}

Eigen::Vector3d Centreline::position(double s) const {
  const int n = num_points();
  if (s < 0.0) return m_points.row(0).transpose() + s * vertex_tangent(0);
  if (s > length()) return m_points.row(n - 1).transpose() + (s - length()) * vertex_tangent(n - 1);
  int segment;
  double fraction;
  locate(s, segment, fraction);
  return ((1.0 - fraction) * m_points.row(segment) + fraction * m_points.row(segment + 1)).transpose();
}

Eigen::Vector3d Centreline::tangent(double s) const {
  int segment;
  double fraction;
  locate(s, segment, fraction);
  return ((1.0 - fraction) * m_tangents.row(segment) + fraction * m_tangents.row(segment + 1)).transpose().normalized();
}

CurvePoint Centreline::project(const Eigen::Vector3d& point) const {
  const int n = num_points();
  CurvePoint best;
  double best_squared = std::numeric_limits<double>::infinity();
  for (int i = 0; i + 1 < n; ++i) {
    const Eigen::Vector3d a = m_points.row(i).transpose();
    const Eigen::Vector3d ab = m_points.row(i + 1).transpose() - a;
    const double segment_length = m_arc[i + 1] - m_arc[i];
    double t = (point - a).dot(ab) / (segment_length * segment_length);
    // the end rays continue the first and last segments' tangents
    if (i > 0) t = std::max(t, 0.0);
    if (i + 2 < n) t = std::min(t, 1.0);
    const Eigen::Vector3d closest = i == 0 && t < 0.0       ? Eigen::Vector3d(a + t * segment_length * vertex_tangent(0))
                                    : i + 2 == n && t > 1.0 ? Eigen::Vector3d(m_points.row(n - 1).transpose() +
                                                                               (t - 1.0) * segment_length * vertex_tangent(n - 1))
                                                            : Eigen::Vector3d(a + t * ab);
    const double d2 = (point - closest).squaredNorm();
    if (d2 < best_squared) {
      best_squared = d2;
      best.s = m_arc[i] + t * segment_length;
    }
  }
  best.distance = std::sqrt(best_squared);
  return best;
}

}  // namespace myofem::cage
