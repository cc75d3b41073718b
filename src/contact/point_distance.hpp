#pragma once
/// @file point_distance.hpp
/// The signed distance to a ball of radius r around a centre point, the
/// building block of spheres and capsules (and of mesh vertices and edges):
/// d = |x - c| - r, grad d = u = (x - c)/|x - c|, Hessian (I - u u^T)/|x - c|
/// minus the directions along which the centre moves with x (a capsule's
/// axis, a mesh edge).

#include "contact/signed_distance.hpp"

namespace myofem::contact {

/// @param[in] x the point; @param[in] centre its closest point on the core
///   (point or segment); @param[in] radius r >= 0
/// @param[in] axis unit direction along which the core is a line (the
///   centre slides with x), or zero for a point core
/// @param[in] fallback_normal used when x is on the core (|x - c| = 0)
DistanceSample ball_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& centre, double radius,
                             const Eigen::Vector3d& axis, const Eigen::Vector3d& fallback_normal);

}  // namespace myofem::contact
