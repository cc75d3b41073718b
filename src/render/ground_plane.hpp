#pragma once
/// @file ground_plane.hpp
/// The ground's geometry, as pure functions: the rectangles of the plane
/// z = height that the renderer draws, split into the part the key light's
/// shadow can reach (drawn with shadow-map taps) and the rest (drawn without,
/// which llvmpipe makes several times cheaper per pixel).

#include <Eigen/Core>

#include <vector>

namespace myofem::render {

/// An axis-aligned rectangle [x0, x1] x [y0, y1] of the ground plane, cm.
struct GroundRect {
  double x0 = 0.0;
  double y0 = 0.0;
  double x1 = 0.0;
  double y1 = 0.0;

  bool is_empty() const { return !(x1 > x0 && y1 > y0); }
  double area() const { return is_empty() ? 0.0 : (x1 - x0) * (y1 - y0); }
};

/// The overlap of two rectangles (empty when they do not overlap).
GroundRect intersection(const GroundRect& first, const GroundRect& second);
/// The smallest rectangle holding both (either may be empty).
GroundRect bounding(const GroundRect& first, const GroundRect& second);

/// Where on the plane z = height the shadows of `points` can fall, for a
/// directional light travelling along `direction`: the bounding rectangle of
/// their projections along it, widened by `margin` on every side. Empty when
/// the light does not shine down (direction.z >= 0) or there are no points.
/// @param[in] direction direction of travel, need not be unit
/// @param[in] points 3 x #points positions, cm (any column stride)
/// @param[in] height the plane's z, cm
/// @param[in] margin cm
GroundRect shadow_reach(const Eigen::Vector3d& direction,
                        const Eigen::Ref<const Eigen::Matrix3Xf, 0, Eigen::OuterStride<>>& points, double height,
                        double margin);

/// `whole` minus `hole` (a rectangle inside it, or empty) as up to four
/// disjoint strips: below and above the hole across the full width, then
/// left and right of it. Empty strips are left out; with an empty hole the
/// answer is `whole` itself.
std::vector<GroundRect> ground_around(const GroundRect& whole, const GroundRect& hole);

}  // namespace myofem::render
