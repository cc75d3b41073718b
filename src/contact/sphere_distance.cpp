#include "contact/sphere_distance.hpp"

#include <stdexcept>

#include "contact/point_distance.hpp"

namespace myofem::contact {

SphereDistance::SphereDistance(const Eigen::Vector3d& centre, double radius) : m_centre(centre), m_radius(radius) {
  if (!(radius > 0.0)) throw std::invalid_argument("SphereDistance: the radius must be > 0");
}

DistanceSample SphereDistance::evaluate(const Eigen::Vector3d& x) const {
  return ball_distance(x, m_centre, m_radius, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
}

}  // namespace myofem::contact
