#pragma once
/// @file section_fit.hpp
/// One cross-section of the cage: an A x B grid of quadratic quadrilaterals
/// (the bricks' sections) fitted around a set of points in the section's
/// plane, as the lattice of a lattice deformer is fitted around a model.
///
/// The fit starts from the points' bounding box (with a margin), which holds
/// them all and has perfect quadrilaterals, and draws each boundary node in
/// along its own direction (side nodes along the side's normal, corners
/// along the diagonal) as far as the points allow: first to the points'
/// envelope, then back out wherever a point lies outside the quadratic
/// boundary curves, until every point is inside. The interior nodes follow
/// the boundary by transfinite (Coons) interpolation. Where the drawn-in
/// shape would make a quadrilateral worse than the requested quality, the
/// boundary is let out again toward the box, as little as that needs.

#include <Eigen/Core>

#include <vector>

namespace myofem::cage {

struct SectionLattice {
  int num_a = 1, num_b = 1;  ///< quadrilaterals along the section's first and second axes
  /// (2 num_a + 1) (2 num_b + 1) positions, (a, b) in cm, index i + (2 num_a + 1) k:
  /// i along a, k along b; corners at even (i, k), mid-edge nodes where one is
  /// odd (where both are, the position is the unused face centre).
  std::vector<Eigen::Vector2d> nodes;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< of the box the fit started from, cm

  int num_i() const { return 2 * num_a + 1; }
  int num_k() const { return 2 * num_b + 1; }
  const Eigen::Vector2d& at(int i, int k) const { return nodes[static_cast<std::size_t>(i + num_i() * k)]; }
  Eigen::Vector2d& at(int i, int k) { return nodes[static_cast<std::size_t>(i + num_i() * k)]; }
};

struct SectionFitOptions {
  int num_a = 1, num_b = 1;
  /// How far inside the boundary every point stays: each point is moved
  /// away from the middle of the points' box by this fraction of its offset
  /// before the fit (so the margin scales with the section along each axis).
  double margin = 0.0;
  /// cm: the box is at least this large about its centre along a and b
  Eigen::Vector2d min_half_extent = Eigen::Vector2d::Zero();
  /// the worst scaled Jacobian a quadrilateral may have (0 < q <= 1)
  double min_quality = 0.5;
  /// where an empty section (no points) is centred, cm
  Eigen::Vector2d empty_centre = Eigen::Vector2d::Zero();
};

/// Fits the lattice around `points` ((a, b), cm).
SectionLattice fit_section(const std::vector<Eigen::Vector2d>& points, const SectionFitOptions& options);

/// The worst scaled Jacobian, det J / (|J_1| |J_2|), of the section's
/// 8-node quadrilaterals at their 3 x 3 Gauss points and corners.
double section_quality(const SectionLattice& lattice);

/// The boundary of the section as a closed polygon, counter-clockwise, each
/// quadratic edge sampled at `per_edge` segments.
std::vector<Eigen::Vector2d> section_outline(const SectionLattice& lattice, int per_edge = 8);

/// Whether `point` lies inside the closed polygon (crossing number).
bool polygon_contains(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& point);

/// The section's area, cm^2 (of its outline).
double section_area(const SectionLattice& lattice);

/// Positions the interior nodes of `lattice` from its boundary nodes by
/// transfinite (Coons) interpolation.
void fill_interior(SectionLattice& lattice);

}  // namespace myofem::cage
