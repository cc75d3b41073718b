#include "contact/capsule_distance.hpp"

#include <Eigen/Geometry>

#include <stdexcept>

#include "contact/point_distance.hpp"

namespace myofem::contact {

CapsuleDistance::CapsuleDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius)
    : m_a(a), m_radius(radius) {
  if (!(radius > 0.0)) throw std::invalid_argument("CapsuleDistance: the radius must be > 0");
  m_length = (b - a).norm();
  if (!(m_length > 1e-12)) throw std::invalid_argument("CapsuleDistance: the end points must differ");
  m_axis = (b - a) / m_length;
}

DistanceSample CapsuleDistance::evaluate(const Eigen::Vector3d& x) const {
  const double along = m_axis.dot(x - m_a);
  // a perpendicular to the axis, for a point on the axis itself
  const Eigen::Vector3d any_normal = m_axis.unitOrthogonal();
  if (along <= 0.0) return ball_distance(x, m_a, m_radius, Eigen::Vector3d::Zero(), any_normal);
  if (along >= m_length) return ball_distance(x, m_a + m_length * m_axis, m_radius, Eigen::Vector3d::Zero(), any_normal);
  // along the cylinder the closest point slides with x: no curvature along the axis
  return ball_distance(x, m_a + along * m_axis, m_radius, m_axis, any_normal);
}

}  // namespace myofem::contact
