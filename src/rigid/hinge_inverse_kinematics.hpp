#pragma once
/// @file hinge_inverse_kinematics.hpp
/// Inverse kinematics of one hinge (the paper's Fig. 17: the forearm follows
/// the end of the muscle): the joint angle that brings a body point closest
/// to a target point.
///
/// Closed form. With r the body point's offset from the hinge and t the
/// target's, both split into parts along the axis a and perpendicular to it,
/// \f[ |R(\phi) r - t|^2 = |r|^2 + |t|^2 - 2 r_a t_a - 2 |r_\perp| |t_\perp| \cos(\phi - \phi^*), \f]
/// \f$ \phi^* = \operatorname{atan2}(a \cdot (r_\perp \times t_\perp), r_\perp \cdot t_\perp) \f$,
/// so the distance is smallest at phi = phi* (the rotation that points r_perp
/// along t_perp) and grows monotonically with the angular distance from it.
/// Within the joint limits, the answer is phi* (the representative
/// phi* + 2 pi k that lies inside them) or, when none does, the limit angularly
/// nearer to it. A target on the axis (t_perp = 0) or a body point on it
/// leaves every angle equally good: the rest angle, clamped to the limits.

#include <Eigen/Core>

#include "rigid/hinge_joint.hpp"

namespace myofem::rigid {

struct HingeFollow {
  double angle = 0.0;     ///< rad, within the joint's limits
  double distance = 0.0;  ///< cm, from the body point at that angle to the target
};

/// @param[in] joint the hinge and its limits
/// @param[in] rest_point body point (cm) at the joint's rest angle
/// @param[in] target world point to follow, cm
HingeFollow follow_target(const HingeJoint& joint, const Eigen::Vector3d& rest_point, const Eigen::Vector3d& target);

}  // namespace myofem::rigid
