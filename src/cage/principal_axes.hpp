#pragma once
/// @file principal_axes.hpp
/// The principal axes of a surface: the eigenvectors of its area-weighted
/// second moments about its area centroid (each triangle's exact second
/// moment, so the answer does not depend on how finely it is tessellated).
/// The first axis is the surface's longest direction, the muscle's first
/// guess of its line of action.

#include <Eigen/Core>

#include "embed/surface_mesh.hpp"

namespace myofem::cage {

struct PrincipalAxes {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();       ///< area centroid, cm
  /// Columns: unit axes by decreasing variance, right-handed. Each axis's
  /// sign is fixed by the surface itself (its third moment along the axis is
  /// made positive, else its largest world component), so a rotated copy of
  /// the surface gets the rotated axes.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();    ///< cm^2, decreasing
};

/// @param[in] vertices #vertices x 3, cm
/// @param[in] triangles #triangles x 3 (orientation does not matter)
PrincipalAxes principal_axes(const embed::SurfaceVertices& vertices, const embed::SurfaceTriangles& triangles);

}  // namespace myofem::cage
