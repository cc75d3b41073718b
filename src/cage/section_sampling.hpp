#pragma once
/// @file section_sampling.hpp
/// A cross-section of the solid a surface encloses, sampled on a grid of
/// points in a plane: each point is inside where the generalised winding
/// number exceeds 1/2. From the inside cells come the section's area,
/// centroid and second moments, which give the centreline (centroids) and
/// the twist (the principal direction of the second moments).

#include <Eigen/Core>

#include <vector>

#include "cage/winding_number.hpp"

namespace myofem::cage {

/// A grid of square cells in a plane: cell (i, j) has its centre at
/// origin + (u0 + (i + 1/2) cell) u + (v0 + (j + 1/2) cell) v.
struct PlaneGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< cm
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();      ///< unit, in the plane
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();      ///< unit, in the plane, normal to u
  double u0 = 0.0, v0 = 0.0;                         ///< cm, the grid's lower corner in plane coordinates
  double cell = 1.0;                                 ///< cm
  int num_u = 0, num_v = 0;

  /// Plane coordinates of cell (i, j)'s centre, cm.
  Eigen::Vector2d centre(int i, int j) const { return {u0 + (i + 0.5) * cell, v0 + (j + 0.5) * cell}; }
  Eigen::Vector3d point(int i, int j) const {
    const Eigen::Vector2d c = centre(i, j);
    return origin + c[0] * u + c[1] * v;
  }
};

/// The grid covering the rectangle [lower, upper] (plane coordinates, cm)
/// with about `cells_across` cells along its longer side.
PlaneGrid grid_over(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                    const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, int cells_across);

/// The grid over [lower, upper] fine enough for a flat section too: 16
/// cells along the longer side, or more to put 6 across the shorter one,
/// but at most 160 along the longer.
PlaneGrid adaptive_grid(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                        const Eigen::Vector2d& lower, const Eigen::Vector2d& upper);

/// The grid of square cells of side `cell` whose lattice is anchored at
/// `origin` (cell corners at whole multiples of `cell` along u and v), wide
/// enough to cover [-half, half]: as the window grows or shrinks, the cells
/// already in it stay where they are, so what it samples changes only
/// where the section itself does.
PlaneGrid anchored_grid(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                        const Eigen::Vector2d& half, double cell);

/// #cells values, index i + num_u * j: the winding number at each cell's
/// centre rounded to a whole number (0 outside, 1 inside, 2 where two
/// shells overlap, ...), at most 100.
std::vector<char> inside_cells(const WindingNumber& winding, const PlaneGrid& grid);

/// The inside cells 8-connected to the inside cell nearest `seed` (plane
/// coordinates), and the other connected parts close to them (a gap at most
/// the seed part's diameter: a muscle's second head, a split belly), but
/// not those farther away (where the plane cuts a strongly bent muscle a
/// second time). Empty when no cell is inside.
std::vector<char> connected_part(const std::vector<char>& inside, const PlaneGrid& grid, const Eigen::Vector2d& seed);

/// Area moments of the inside cells.
struct SectionMoments {
  double area = 0.0;                                     ///< cm^2
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();    ///< plane coordinates, cm
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  ///< about the centroid, cm^2 (cells as squares)
  double radius = 0.0;  ///< largest distance from the centroid to an inside cell's far corner, cm
  Eigen::Vector2d major_axis = Eigen::Vector2d::UnitX();  ///< unit, the covariance's principal direction
  double major_extent = 0.0;  ///< cm: the farthest cell edge from the centroid along major_axis
  double minor_extent = 0.0;  ///< cm: likewise normal to it
  int num_cells = 0;
  int covered_cells = 0;  ///< the cells counted by their winding number (an overlap twice)
};
SectionMoments section_moments(const std::vector<char>& inside, const PlaneGrid& grid);

}  // namespace myofem::cage
