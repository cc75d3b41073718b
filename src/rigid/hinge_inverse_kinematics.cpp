#include "rigid/hinge_inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace myofem::rigid {

namespace {

/// Angular distance between two angles on the circle, in [0, pi].
double circle_distance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 2.0 * M_PI);
  return std::min(d, 2.0 * M_PI - d);
}

double clamp_to_limits(const HingeJoint& joint, double best) {
  // the representative of best + 2 pi k nearest the middle of the limits
  const double middle = 0.5 * (joint.min_angle + joint.max_angle);
  const double candidate = best + 2.0 * M_PI * std::round((middle - best) / (2.0 * M_PI));
  if (candidate >= joint.min_angle && candidate <= joint.max_angle) return candidate;
  for (double shifted : {candidate - 2.0 * M_PI, candidate + 2.0 * M_PI})
    if (shifted >= joint.min_angle && shifted <= joint.max_angle) return shifted;
  // outside: the distance grows with the angular distance, so take the nearer limit
  return circle_distance(joint.min_angle, best) <= circle_distance(joint.max_angle, best) ? joint.min_angle
                                                                                          : joint.max_angle;
}

}  // namespace

HingeFollow follow_target(const HingeJoint& joint, const Eigen::Vector3d& rest_point, const Eigen::Vector3d& target) {
  const Eigen::Vector3d& a = joint.axis;
  const Eigen::Vector3d r = rest_point - joint.hinge, t = target - joint.hinge;
  const Eigen::Vector3d r_perp = r - a.dot(r) * a, t_perp = t - a.dot(t) * a;
  const double scale = std::max({r.norm(), t.norm(), 1e-300});
  double angle = std::clamp(joint.rest_angle, joint.min_angle, joint.max_angle);
  if (r_perp.norm() > 1e-12 * scale && t_perp.norm() > 1e-12 * scale) {
    // phi* is the rotation from the rest angle; the joint angle adds rest_angle
    const double rotation = std::atan2(a.dot(r_perp.cross(t_perp)), r_perp.dot(t_perp));
    angle = clamp_to_limits(joint, joint.rest_angle + rotation);
  }
  return {angle, (joint.point(rest_point, angle) - target).norm()};
}

}  // namespace myofem::rigid
