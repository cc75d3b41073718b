#pragma once
/// @file vertex_welding.hpp
/// Turns a triangle soup into an indexed surface: vertices closer than a
/// tolerance become one (duplicated vertices, the seams of exporters that
/// split vertices by normal or texture coordinate), triangles that collapse
/// are dropped, and a triangle repeated over the same three vertices is kept
/// once (a repeated face would make its edges look non-manifold to the
/// orientation, and an opposite copy would cancel it in the winding number).

#include "embed/surface_mesh.hpp"

namespace myofem::cage {

struct WeldedSurface {
  embed::SurfaceVertices vertices;    ///< #welded x 3, cm: the first of each group
  embed::SurfaceTriangles triangles;  ///< #kept x 3, into `vertices`
  int num_merged_vertices = 0;        ///< input vertices that joined an earlier one
  int num_dropped_triangles = 0;      ///< collapsed or repeated triangles
};

/// Welds vertices within `tolerance` of an earlier vertex (in input order, so
/// the result is deterministic) and drops degenerate and repeated triangles.
/// @param[in] vertices #vertices x 3, cm
/// @param[in] triangles #triangles x 3 indices into `vertices`
/// @param[in] tolerance cm, >= 0 (0: exactly equal positions only)
WeldedSurface weld_vertices(const embed::SurfaceVertices& vertices, const embed::SurfaceTriangles& triangles,
                            double tolerance);

}  // namespace myofem::cage
