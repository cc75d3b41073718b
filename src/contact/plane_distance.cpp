#include "contact/plane_distance.hpp"

#include <stdexcept>

namespace myofem::contact {

PlaneDistance::PlaneDistance(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) : m_point(point) {
  if (!(normal.norm() > 1e-12)) throw std::invalid_argument("PlaneDistance: the normal must not be zero");
  m_normal = normal.normalized();
}

DistanceSample PlaneDistance::evaluate(const Eigen::Vector3d& x) const {
  DistanceSample s;
  s.distance = m_normal.dot(x - m_point);
  s.normal = m_normal;
  return s;
}

}  // namespace myofem::contact
