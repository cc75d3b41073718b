#pragma once
/// @file closest_point_on_triangle.hpp
/// The closest point of a triangle to a point, and which feature it lies on
/// (the face, one of its edges or one of its corners), by Voronoi regions
/// (Ericson, Real-Time Collision Detection, 5.1.5).

#include <Eigen/Core>

namespace myofem::contact {

/// Where on the triangle the closest point lies. Edge k runs from corner k
/// to corner (k + 1) % 3.
enum class TriangleFeature { face, edge0, edge1, edge2, corner0, corner1, corner2 };

struct TrianglePoint {
  Eigen::Vector3d point;
  TriangleFeature feature = TriangleFeature::face;
};

TrianglePoint closest_point_on_triangle(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                        const Eigen::Vector3d& c);

}  // namespace myofem::contact
