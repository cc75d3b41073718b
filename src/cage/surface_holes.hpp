#pragma once
/// @file surface_holes.hpp
/// The holes of a consistently wound surface: loops of boundary edges (edges
/// that one triangle alone uses), each closed by a fan of triangles about
/// its centroid. The fans make the enclosed volume measurable and let the
/// caller judge a hole's size: a missing triangle is a hole a cage can
/// ignore, an open end of a tube is not.

#include <Eigen/Core>

#include <vector>

#include "embed/surface_mesh.hpp"

namespace myofem::cage {

struct Hole {
  std::vector<int> loop;      ///< vertex indices in the direction the surface runs them
  Eigen::Vector3d centroid;   ///< mean of the loop's vertices, cm
  double area = 0.0;          ///< of the closing fan, cm^2
  double diameter = 0.0;      ///< largest distance between two loop vertices, cm
};

/// Finds the boundary loops. An edge used by exactly one triangle is a
/// boundary edge; edges of three or more triangles are not. Where a vertex
/// starts several boundary edges the loop takes the lowest-numbered one.
/// @param[in] vertices #vertices x 3, cm
/// @param[in] triangles #triangles x 3, consistently wound
std::vector<Hole> find_holes(const embed::SurfaceVertices& vertices, const embed::SurfaceTriangles& triangles);

/// The fan triangles that close every hole, wound like the surface around
/// them; their apex vertices are appended to `vertices` (one per hole).
/// @param[in,out] vertices grows by holes.size() rows
/// @param[in] holes as find_holes returns them
/// @return #fan triangles x 3
embed::SurfaceTriangles close_holes(embed::SurfaceVertices& vertices, const std::vector<Hole>& holes);

}  // namespace myofem::cage
