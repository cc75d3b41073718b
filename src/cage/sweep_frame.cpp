#include "cage/sweep_frame.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace myofem::cage {

namespace {

Eigen::Vector3d normal_part(const Eigen::Vector3d& v, const Eigen::Vector3d& tangent) {
  return (v - v.dot(tangent) * tangent).normalized();
}

}  // namespace

SweepFrame::SweepFrame(Centreline centreline, const Eigen::Vector3d& first_normal,
                       const std::function<double(double)>& twist)
    : m_centreline(std::move(centreline)) {
  const int n = m_centreline.num_points();
  const Eigen::Vector3d t0 = m_centreline.vertex_tangent(0);
  Eigen::Vector3d r = first_normal - first_normal.dot(t0) * t0;
  if (!(r.norm() > 1e-9 * first_normal.norm()))
    throw std::invalid_argument("SweepFrame: the first normal lies along the tangent");
  r.normalize();
  m_rmf.resize(n, 3);
  m_rmf.row(0) = r.transpose();
  // double reflection: reflect in the plane bisecting x_i x_{i+1}, then in
  // the one that takes the reflected tangent onto t_{i+1}
  for (int i = 0; i + 1 < n; ++i) {
    const Eigen::Vector3d v1 = (m_centreline.points().row(i + 1) - m_centreline.points().row(i)).transpose();
    const double c1 = v1.squaredNorm();
    const Eigen::Vector3d ri = m_rmf.row(i).transpose();
    const Eigen::Vector3d ti = m_centreline.vertex_tangent(i);
    const Eigen::Vector3d r_left = ri - (2.0 / c1) * v1.dot(ri) * v1;
    const Eigen::Vector3d t_left = ti - (2.0 / c1) * v1.dot(ti) * v1;
    const Eigen::Vector3d v2 = m_centreline.vertex_tangent(i + 1) - t_left;
    const double c2 = v2.squaredNorm();
    Eigen::Vector3d next = c2 > 1e-30 ? Eigen::Vector3d(r_left - (2.0 / c2) * v2.dot(r_left) * v2) : r_left;
    m_rmf.row(i + 1) = normal_part(next, m_centreline.vertex_tangent(i + 1)).transpose();
  }
  m_twist = twist;
}

SweepFrame SweepFrame::twisted(const std::function<double(double)>& twist) const {
  SweepFrame out = *this;
  out.m_twist = twist;
  return out;
}

SweepFrame SweepFrame::translated(const Eigen::Vector3d& offset) const {
  SweepFrame out = *this;
  out.m_centreline = Centreline(m_centreline.points().rowwise() + offset.transpose());
  return out;
}

void SweepFrame::untwisted_normals(double s, Eigen::Vector3d& r1, Eigen::Vector3d& r2) const {
  int segment;
  double fraction;
  m_centreline.locate(s, segment, fraction);
  const Eigen::Vector3d t = m_centreline.tangent(s);
  r1 = normal_part(((1.0 - fraction) * m_rmf.row(segment) + fraction * m_rmf.row(segment + 1)).transpose(), t);
  r2 = t.cross(r1);
}

void SweepFrame::normals(double s, Eigen::Vector3d& n1, Eigen::Vector3d& n2) const {
  Eigen::Vector3d r1, r2;
  untwisted_normals(s, r1, r2);
  if (!m_twist) {
    n1 = r1;
    n2 = r2;
    return;
  }
  const double phi = m_twist(s), c = std::cos(phi), sn = std::sin(phi);
  n1 = c * r1 + sn * r2;
  n2 = -sn * r1 + c * r2;
}

Eigen::Vector3d SweepFrame::to_tube(const Eigen::Vector3d& point) const {
  // the polyline's closest point, then s moved until the offset is normal to
  // the smooth tangent that to_world's normals are normal to
  double s = m_centreline.project(point).s;
  for (int it = 0; it < 3; ++it) s += (point - m_centreline.position(s)).dot(m_centreline.tangent(s));
  Eigen::Vector3d n1, n2;
  normals(s, n1, n2);
  const Eigen::Vector3d offset = point - m_centreline.position(s);
  return {s, offset.dot(n1), offset.dot(n2)};
}

Eigen::Vector3d SweepFrame::to_world(const Eigen::Vector3d& tube) const {
  Eigen::Vector3d n1, n2;
  normals(tube[0], n1, n2);
  return m_centreline.position(tube[0]) + tube[1] * n1 + tube[2] * n2;
}

}  // namespace myofem::cage
