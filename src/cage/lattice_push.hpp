#pragma once
/// @file lattice_push.hpp
/// Lets a cage out where surface points fell outside it. Each point outside
/// a brick pulls the nodes of that brick's outer faces that carry it (those
/// with positive shape functions at its nearest point of the brick) out
/// along the section outline's normal, in proportion to their shape
/// functions and by enough that the face passes the point: the least such
/// move of the nodes, spread a little to their neighbours so the face bulges
/// smoothly. Nodes only move out, so the points already inside stay inside.

#include <Eigen/Core>

#include <vector>

#include "cage/cage_lattice.hpp"

namespace myofem::cage {

/// A point outside the cage: the brick it lies nearest, its nearest point's
/// natural coordinates in it, and how far outside it is.
struct OutsidePoint {
  int element = -1;
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();
  double distance = 0.0;  ///< cm
};

/// @param[in,out] lattice the cage's lattice; its outer nodes move out, then
///   each changed section's inner nodes follow (fill_interior)
/// @param[in] outside the points outside
/// @param[in] overshoot the nodes move this factor of their share of each
///   point's distance (the face follows them only in part), and 0.2% of their
///   distance from the section's centre more
/// @param[in] min_quality a pushed section whose quadrilaterals fall below
///   this scaled Jacobian is let out toward its bounding box until they do not
void push_lattice_out(CageLattice& lattice, const std::vector<OutsidePoint>& outside, double overshoot = 2.0,
                      double min_quality = 0.4);

}  // namespace myofem::cage
