#pragma once
/// @file closed_surface.hpp
/// A user's surface made ready for the inside test, or refused: vertices
/// welded, triangles wound consistently and outward, small holes closed by
/// fans, the generalised winding number built over the result. A surface
/// that encloses no volume (a sheet, an open tube, a double-sided sheet, no
/// faces) is refused with one line saying why.

#include <memory>
#include <string>
#include <vector>

#include "cage/principal_axes.hpp"
#include "cage/winding_number.hpp"
#include "embed/surface_mesh.hpp"

namespace myofem::cage {

/// Where a surface is refused: holes larger than this fraction of its area...
inline constexpr double max_hole_area_fraction = 0.02;
/// ...or one hole wider than this fraction of the surface's thickness (its
/// extent along the least principal axis): the open end of a tube.
inline constexpr double max_hole_width_fraction = 0.5;

struct ClosedSurface {
  /// #vertices x 3, cm: the welded vertices, then one apex per closed hole.
  embed::SurfaceVertices vertices;
  /// #triangles x 3: the surface's own triangles, consistently wound outward.
  embed::SurfaceTriangles triangles;
  /// The fans that close the holes (apexes at the end of `vertices`).
  embed::SurfaceTriangles hole_fans;
  std::shared_ptr<const WindingNumber> winding;  ///< over triangles and fans
  PrincipalAxes axes;
  double area = 0.0;    ///< cm^2, of the surface's own triangles
  double volume = 0.0;  ///< cm^3, enclosed by triangles and fans
  int num_holes = 0;
  int num_boundary_edges = 0;
  double hole_area = 0.0;      ///< cm^2, of all fans
  int num_flipped = 0;         ///< triangles turned to agree with their neighbours or to face out
  int num_merged_vertices = 0; ///< duplicates welded
  int num_pieces = 0;          ///< edge-connected pieces
  std::vector<std::string> warnings;  ///< one line each, without "warning: "
};

/// Prepares `surface` (as embed::load_surface returns it, cm).
/// @param[in] surface the loaded surface
/// @param[in] file named in errors and warnings
/// @throws InputError(file, 0, why) when the surface encloses no volume
ClosedSurface close_surface(const embed::TriangleMesh& surface, const std::string& file);

}  // namespace myofem::cage
