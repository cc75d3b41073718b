#pragma once
/// @file centreline_fit.hpp
/// Finds a muscle's centreline and the twist of its sections from its
/// surface:
///  1. slices normal to the principal axis, each sampled with the winding
///     number; their centroids, smoothed by a weighted least-squares cubic,
///     give a first centreline;
///  2. twice more, slices normal to that curve (so a bent muscle is cut
///     square), each keeping only the part of the section connected to the
///     curve (a plane through a strongly bent muscle may cut it twice); the
///     centroids, smoothed by a quartic in arc length (or a lower degree
///     where the quartic bends too sharply for the sections' size), give
///     the centreline, with its rotation-minimising frame (the twist comes
///     later, from the cage's own sections: section_twist.hpp).

#include <string>
#include <vector>

#include "cage/closed_surface.hpp"
#include "cage/sweep_frame.hpp"

namespace myofem::cage {

/// One sampled cross-section normal to the final centreline's forerunner.
struct StationSection {
  double s = 0.0;                  ///< arc length on the final centreline, cm
  Eigen::Vector3d centroid;        ///< cm
  double area = 0.0;               ///< cm^2
  Eigen::Vector3d major_axis;      ///< unit, world: the section's principal direction
  double major_width = 0.0;        ///< cm: sqrt(12 lambda_max), the width of a rectangle of that variance
  double minor_width = 0.0;        ///< cm: sqrt(12 lambda_min)
};

struct SweepFit {
  SweepFrame frame;  ///< rotation-minimising, untwisted
  std::vector<StationSection> sections;  ///< the last pass's stations that cut the solid
  double largest_section_radius = 0.0;   ///< cm, over the stations
  /// The stations' inside area over their area counted by winding number:
  /// 1 for a surface of one shell, below 1 where shells overlap (two heads
  /// drawn as two closed surfaces), whose volumes the divergence theorem
  /// then counts twice; times it, that volume is the union's.
  double union_fraction = 1.0;
};

/// @param[in] surface the prepared surface
/// @param[in] file named in errors
/// @param[in] max_degree the highest polynomial degree of the centreline (4;
///   lower is straighter; 1 is a straight line). Within it, the highest degree
///   is taken whose curvature times the local section radius stays below 0.4,
///   so the bricks on the inside of a bend do not fold.
/// @throws InputError(file, 0, ...) when no slice cuts any enclosed volume
SweepFit fit_sweep(const ClosedSurface& surface, const std::string& file, int max_degree = 4);

}  // namespace myofem::cage
