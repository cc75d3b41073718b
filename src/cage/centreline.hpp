#pragma once
/// @file centreline.hpp
/// A muscle's centreline as a dense polyline parameterised by arc length,
/// continued as straight rays beyond both ends (so every point of the
/// surface, tips included, has an arc-length coordinate).

#include <Eigen/Core>

#include <vector>

namespace myofem::cage {

/// Where a point lies relative to the centreline.
struct CurvePoint {
  double s = 0.0;         ///< arc length of its closest point (negative before the start, > length() past the end), cm
  double distance = 0.0;  ///< from the closest point, cm
};

class Centreline {
 public:
  Centreline() = default;
  /// @param[in] points #points x 3, cm, at least 2, consecutive ones distinct
  /// @throws std::invalid_argument otherwise
  explicit Centreline(const Eigen::Matrix<double, Eigen::Dynamic, 3>& points);

  double length() const { return m_arc.back(); }
  int num_points() const { return static_cast<int>(m_points.rows()); }
  const Eigen::Matrix<double, Eigen::Dynamic, 3>& points() const { return m_points; }
  /// Arc length of point i, cm.
  double arc_length(int i) const { return m_arc[i]; }

  /// The point at arc length s (on the end rays outside [0, length()]), cm.
  Eigen::Vector3d position(double s) const;
  /// The unit tangent at s: the polyline's vertex tangents (central
  /// differences) interpolated linearly, constant on the end rays.
  Eigen::Vector3d tangent(double s) const;
  /// The unit tangent at point i.
  Eigen::Vector3d vertex_tangent(int i) const { return m_tangents.row(i).transpose(); }
  /// The closest point of the polyline and its end rays.
  CurvePoint project(const Eigen::Vector3d& point) const;

  /// Segment index and fraction in [0, 1] for arc length s, clamped to the polyline.
  void locate(double s, int& segment, double& fraction) const;

 private:
  Eigen::Matrix<double, Eigen::Dynamic, 3> m_points;
  Eigen::Matrix<double, Eigen::Dynamic, 3> m_tangents;
  std::vector<double> m_arc;
};

}  // namespace myofem::cage
