#pragma once
/// @file section_twist.hpp
/// How the cage's sections turn about the centreline: at each level the
/// principal direction of the convex hull of the surface's section there
/// (its area's second moments, so the density of the points does not
/// matter), unwrapped as a direction (mod pi) along the levels and
/// smoothed, so that a twisted, flattened muscle keeps its bricks along its
/// width while neighbouring bricks turn gently.

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace myofem::cage {

struct SectionOrientation {
  double angle = 0.0;       ///< rad, of the principal direction from the first axis (mod pi)
  double anisotropy = 0.0;  ///< 1 - lambda_min / lambda_max of the hull's area moments: 0 round, 1 flat
  double area = 0.0;        ///< of the hull, cm^2
};

/// The orientation of the convex hull of `points` ((a, b), cm); anisotropy 0
/// for fewer than three points or a hull of no area.
SectionOrientation section_orientation(const std::vector<Eigen::Vector2d>& points);

/// The convex hull (Andrew's monotone chain), counter-clockwise, no repeated ends.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

/// Smoothed angles along the levels: each level's angle taken mod pi nearest
/// its predecessor's, then x minimising
///   sum_j w_j (x_j - angle_j)^2 + stiffness sum_j (x_{j+1} - 2 x_j + x_{j-1})^2
///     + 0.02 sum_j (x_{j+1} - x_j)^2 + prior (mean_j x_j)^2
/// with w_j rising smoothly from 0 to 1 as the anisotropy goes from 0.1 to
/// 0.3 (rounder sections do not say which way they point) and as the hull's
/// area goes from a fifth to half the largest's (a tip's few points say
/// little). A linear turn of elongated sections passes
/// almost unchanged; the slope and mean terms, small next to a
/// well-elongated section's weight, hold the frame at its own orientation
/// (angle 0) where the sections are nearly round, so that a round muscle's
/// cage does not turn with the noise of its tessellation. All zero when no
/// section is elongated.
std::vector<double> smooth_twist(const std::vector<SectionOrientation>& levels, double stiffness = 1.0,
                                 double prior = 0.2);

/// The twist phi(s) through (level_s[j], angles[j]), linear between levels,
/// constant beyond the first and last.
std::function<double(double)> twist_between_levels(std::vector<double> level_s, std::vector<double> angles);

/// (a, b) in a frame turned by `angle` about the tangent: (c a + s b, -s a + c b).
Eigen::Vector2d in_turned_frame(const Eigen::Vector2d& ab, double angle);

}  // namespace myofem::cage
