#pragma once
/// @file tendon_segment.hpp
/// One tendon between two moving ends: a muscle node x and its attachment p
/// on another body (a bone on a hinge). With l = |p - x| and e = (p - x) / l,
/// the tension is T = F0_t f_T((l - l0) / l0) (zero when slack), the pull on
/// the node T e and on the attachment -T e, and the Hessian of the tendon's
/// energy W(l) (dW/dl = T) in x, which is also its Hessian in p and minus
/// the cross one, is
///   H = T' e e^T + (T / l) (I - e e^T),   T' = dT/dl.
/// A caller chains H through p's own coordinates (the joint angle).

#include <Eigen/Core>

namespace myofem::muscle {

struct TendonSegment {
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< e, from the node toward the attachment
  double length = 0.0;                                  ///< l, cm
  double tension = 0.0;                                 ///< T, dyne
  double stiffness = 0.0;                               ///< T' = dT/dl, dyne/cm
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();    ///< H, dyne/cm
};

/// @param[in] node x, cm; @param[in] attachment p, cm
/// @param[in] rest_length l0 > 0, cm; @param[in] max_force F0_t, dyne
/// Ends closer than 1e-12 cm pull nothing (no direction).
TendonSegment tendon_segment(const Eigen::Vector3d& node, const Eigen::Vector3d& attachment, double rest_length,
                             double max_force);

/// A segment's Kelvin-Voigt tension (muscle/tendon.hpp's law, the tendon's
/// own damping) at the rate of its length dl/dt, cm/s: T, T' at a fixed
/// rate and H of the damped tendon, and dT/dl' (dyne s/cm) in `damping`.
/// As a [joint]'s tendons, c's change with l is left out of T'.
/// @param[in] damping_ratio zeta; @param[in] node_mass m, g
TendonSegment viscous_tendon_segment(const TendonSegment& elastic, double rate, double damping_ratio, double node_mass,
                                     double& damping);

}  // namespace myofem::muscle
