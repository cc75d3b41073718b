#pragma once
/// @file section_twist.hpp
/// How the cage's sections turn about the centreline: at each level the
/// principal direction of the convex hull of the surface's section there
/// (its area's second moments, so the density of the points does not
/// matter), unwrapped as a direction (mod pi) along the levels and
/// smoothed, so that a twisted, flattened muscle keeps its bricks along its
/// width while neighbouring bricks turn gently.

#include <Eigen/Core>

#include <vector>

namespace myofem::cage {

struct SectionOrientation {
  double angle = 0.0;       ///< rad, of the principal direction from the first axis (mod pi)
  double anisotropy = 0.0;  ///< 1 - lambda_min / lambda_max of the hull's area moments: 0 round, 1 flat
};

/// The orientation of the convex hull of `points` ((a, b), cm); anisotropy 0
/// for fewer than three points or a hull of no area.
SectionOrientation section_orientation(const std::vector<Eigen::Vector2d>& points);

/// The convex hull (Andrew's monotone chain), counter-clockwise, no repeated ends.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

/// Smoothed angles along the levels: each level's angle taken mod pi nearest
/// its predecessor's, then x minimising
///   sum_j w_j (x_j - angle_j)^2 + stiffness sum_j (x_{j+1} - 2 x_j + x_{j-1})^2
/// with w_j the anisotropy above 0.1 (rounder sections do not say which
/// way they point); a linear turn passes unchanged. All zero when no
/// section is elongated.
std::vector<double> smooth_twist(const std::vector<SectionOrientation>& levels, double stiffness = 1.0);

}  // namespace myofem::cage
