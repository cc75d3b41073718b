#pragma once
/// @file point_triangle_distance.hpp
/// The signed distance from a point x to a triangle (p0, p1, p2) whose
/// corners move too, with its gradient and Hessian in all twelve coordinates
/// y = [x; p0; p1; p2]: what contact between two deforming bodies needs,
/// where the surface's nodes are unknowns as much as the point is.
///
/// With q = sum_i w_i p_i the closest point (barycentric weights w on the
/// closest feature: the face, an edge or a corner) and n the outward unit
/// normal there (the face's normal, or +-(x - q)/|x - q| on an edge or a
/// corner, signed by the feature's pseudo-normal):
///   d = n . (x - q),   grad d = [n; -w0 n; -w1 n; -w2 n]
/// (the closest point stays closest to first order: the envelope theorem).
/// The Hessian is the derivative of that gradient,
///   H = [dn/dy; -w_i dn/dy - n dw_i/dy],
/// with dw/dy from differentiating the closest point's stationarity
/// E^T (x - q) = 0 (E the feature's edge vectors) and dn/dy from the face
/// normal N/|N|, N = (p1 - p0) x (p2 - p0), or from (x - q)/|x - q|. H is
/// symmetric (a Hessian); on a face d is linear in x (H_xx = 0).
///
/// A force p(d) grad d (or any multiple of grad d) applied to x and to the
/// corners sums to zero, (1 - sum w_i) p n, and has no moment, since
/// x - q is parallel to n: Newton's third law holds to round-off.

#include <Eigen/Core>

#include "contact/closest_point_on_triangle.hpp"

namespace myofem::contact {

struct PointTriangleDistance {
  double distance = 0.0;                                             ///< cm, > 0 outside
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();                 ///< d d / d x, unit
  Eigen::Vector3d weights = Eigen::Vector3d::Zero();                 ///< w, sum 1, zero off the feature
  Eigen::Matrix<double, 12, 1> gradient = Eigen::Matrix<double, 12, 1>::Zero();    ///< d d / d y
  Eigen::Matrix<double, 12, 12> hessian = Eigen::Matrix<double, 12, 12>::Zero();  ///< 1/cm
};

/// @param[in] x the point, cm; @param[in] p0, p1, p2 the corners, cm, counter-clockwise seen from outside
/// @param[in] closest closest_point_on_triangle(x, p0, p1, p2) (its feature decides the case)
/// @param[in] pseudo_normal the feature's pseudo-normal (see pseudo_normals.hpp): on an
///   edge or a corner, d < 0 where (x - q) . pseudo_normal < 0; it is also the normal
///   when x lies on the feature itself (the Hessian is then left zero: it is unbounded there)
/// @param[in] with_hessian false leaves the Hessian zero (forces only)
PointTriangleDistance point_triangle_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& p0,
                                              const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                              const TrianglePoint& closest, const Eigen::Vector3d& pseudo_normal,
                                              bool with_hessian = true);

}  // namespace myofem::contact
