#pragma once
/// @file hinged_body.hpp
/// A rigid body on a hinge (the forearm with a load in the hand), one
/// generalized coordinate theta (the joint angle, rad):
/// \f[ I \ddot\theta = Q(\theta, \dot\theta) + Q_{tendon}, \qquad
///     Q = Q_{gravity} + Q_{applied} + Q_{limit} - c \dot\theta, \f]
/// with \f$ Q_{gravity} = (m g \cdot c'(\theta) + m_h g \cdot h'(\theta)) \f$ (c the
/// centre of mass, h the hand point, ' = d/dtheta), a constant world force
/// F at the insertion point \f$ Q_{applied} = F \cdot p'(\theta) \f$, and the
/// joint limits as a smooth stiff spring, C1 at the limit:
/// \f$ Q_{limit} = -k (\theta - \theta_{max})^2 \f$ beyond the upper limit,
/// \f$ +k (\theta_{min} - \theta)^2 \f$ below the lower one. Units: dyne cm
/// (torques), g cm^2 (I), dyne cm s (c), dyne cm / rad^2 (k).

#include <Eigen/Core>

#include "rigid/hinge_joint.hpp"

namespace myofem::rigid {

struct HingedBody {
  HingeJoint joint;
  double mass = 0.0;                                   ///< g
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< at the rest angle, cm
  double inertia = 0.0;            ///< about the axis, body and hand load together, g cm^2 (> 0)
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();      ///< hand point at the rest angle, cm
  double hand_mass = 0.0;                              ///< point mass at the hand, g
  Eigen::Vector3d insertion = Eigen::Vector3d::Zero(); ///< tendon insertion at the rest angle, cm
  Eigen::Vector3d applied_force = Eigen::Vector3d::Zero();  ///< constant world force at the insertion, dyne
  double damping = 0.0;            ///< viscous joint damping c, dyne cm s
  double limit_stiffness = 0.0;    ///< k, dyne cm / rad^2

  /// Inertia of a uniform rod from the hinge to the hand plus the hand mass, g cm^2.
  double rod_inertia() const;

  /// Q without the tendon part, dyne cm.
  /// @param[in] gravity cm/s^2
  double generalized_force(double angle, double rate, const Eigen::Vector3d& gravity) const;
  /// -dQ/dtheta, dyne cm / rad.
  double stiffness(double angle, const Eigen::Vector3d& gravity) const;
  /// -dQ/dtheta_dot = c, dyne cm s.
  double damping_coefficient() const { return damping; }
};

}  // namespace myofem::rigid
