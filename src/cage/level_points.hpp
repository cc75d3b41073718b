#pragma once
/// @file level_points.hpp
/// The points each level of the cage must hold, in the level's section
/// plane: the surface's section there (where its edges cross the plane of
/// constant arc length s_j), and the held points within a fraction of a
/// level spacing of it. The crossing points make a section of a coarse
/// surface exact, whatever its vertex spacing; the nearby points keep its
/// vertices, and the points inside its large triangles, in view.

#include <Eigen/Core>

#include <vector>

#include "embed/surface_mesh.hpp"

namespace myofem::cage {

struct LevelPoints {
  std::vector<double> level_s;                         ///< arc lengths of the levels, cm, evenly spaced
  std::vector<std::vector<Eigen::Vector2d>> points;    ///< per level, (a, b) in cm: all it must hold
  /// per level, the crossing points alone: the surface's section there, which
  /// (unlike the nearby points, a ring of which a bent level plane may take
  /// only in part) shows the section's shape and so its orientation
  std::vector<std::vector<Eigen::Vector2d>> sections;
};

/// @param[in] tube tube coordinates (s, a, b) of the held points; the
///   surface's vertices first, in its order (the triangles index them)
/// @param[in] triangles the surface's triangles
/// @param[in] lo, hi the first and last level's s, cm
/// @param[in] num_levels at least 2
/// @param[in] window a level takes the points within this many level spacings
LevelPoints level_points(const std::vector<Eigen::Vector3d>& tube, const embed::SurfaceTriangles& triangles, double lo,
                         double hi, int num_levels, double window);

/// The smallest half-extents (a, b) each level's box must have, per level:
/// `fraction` of the widest level's half-extents along each axis, and no
/// less than any level's half-extent less `max_slope` times their distance
/// along s, so the cage's outline slopes by at most atan(max_slope) from one
/// level to the next (a blunt tip would otherwise make the last bricks
/// wedges with flattened corners).
std::vector<Eigen::Vector2d> least_half_extents(const LevelPoints& levels, double fraction, double max_slope);

}  // namespace myofem::cage
