#include "rigid/hinged_body.hpp"

namespace myofem::rigid {

double HingedBody::rod_inertia() const {
  const double length2 = (hand - joint.hinge).squaredNorm();
  return mass * length2 / 3.0 + hand_mass * length2;
}

double HingedBody::generalized_force(double angle, double rate, const Eigen::Vector3d& gravity) const {
  double q = mass * gravity.dot(joint.point_rate(center_of_mass, angle)) +
             hand_mass * gravity.dot(joint.point_rate(hand, angle)) +
             applied_force.dot(joint.point_rate(insertion, angle)) - damping * rate;
  if (angle > joint.max_angle) q -= limit_stiffness * (angle - joint.max_angle) * (angle - joint.max_angle);
  if (angle < joint.min_angle) q += limit_stiffness * (joint.min_angle - angle) * (joint.min_angle - angle);
  return q;
}

double HingedBody::stiffness(double angle, const Eigen::Vector3d& gravity) const {
  double k = -(mass * gravity.dot(joint.point_curvature(center_of_mass, angle)) +
               hand_mass * gravity.dot(joint.point_curvature(hand, angle)) +
               applied_force.dot(joint.point_curvature(insertion, angle)));
  if (angle > joint.max_angle) k += 2.0 * limit_stiffness * (angle - joint.max_angle);
  if (angle < joint.min_angle) k += 2.0 * limit_stiffness * (joint.min_angle - angle);
  return k;
}

}  // namespace myofem::rigid
