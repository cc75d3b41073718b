#pragma once
/// @file cage_builder.hpp
/// `myofem cage`'s pipeline: from a user's surface to a C3D20 cage that
/// holds every vertex of it.
///  1. close_surface: weld, orient, close small holes, or refuse;
///  2. fit_sweep: the centreline and the sections' twist;
///  3. every vertex (and, on coarse surfaces, points inside its larger
///     triangles) in tube coordinates (s, a, b);
///  4. 2C + 1 levels along s, each section fitted around the surface's
///     section there (level_points.hpp), turned with the sections' twist;
///  5. the mesh, every vertex located in it; where one fell outside, the
///     outline is pushed out (cage_containment.hpp), until none does.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "cage/cage_lattice.hpp"
#include "cage/closed_surface.hpp"
#include "cage/sweep_frame.hpp"
#include "embed/surface_mesh.hpp"
#include "fem/mesh.hpp"

namespace myofem::cage {

struct CageOptions {
  /// Bricks across the section's widest axis, across the other, and along
  /// the centreline; default chosen from the shape (default_bricks).
  std::optional<Eigen::Vector3i> bricks;
  /// Each point keeps this fraction of its section's half-width from the cage's boundary.
  double margin_fraction = 0.03;
  /// The worst scaled Jacobian a section's quadrilaterals may have; the
  /// bricks' is close to it.
  double min_section_quality = 0.5;
};

/// The largest brick counts accepted (a cage is a lattice around a surface,
/// not a fine mesh of it).
inline constexpr int max_bricks_across = 8;
inline constexpr int max_bricks_along = 40;

/// The default brick counts for a muscle of this length and these mean
/// section widths (cm): flat sections get more bricks across their width
/// than their thickness, and the length is cut into bricks about as long
/// as the muscle is wide (at least 4, at most 8), which keeps a generated
/// clip quick.
Eigen::Vector3i default_bricks(double length, double major_width, double minor_width);

struct Cage {
  fem::Mesh mesh;
  CageLattice lattice;
  SweepFrame frame;
  Eigen::Vector3i bricks = Eigen::Vector3i::Ones();
  double length = 0.0;              ///< cm, of the cage along its centreline
  double surface_length = 0.0;      ///< cm, of the surface along the centreline (tip to tip)
  double surface_volume = 0.0;      ///< cm^3, enclosed by the surface
  double surface_area = 0.0;        ///< cm^2
  double cage_volume = 0.0;         ///< cm^3
  double worst_scaled_jacobian = 0.0;
  double min_jacobian = 0.0;        ///< smallest det J at a Gauss point, cm^3
  int num_vertices = 0;             ///< of the surface as loaded
  int num_triangles = 0;
  int num_holes = 0;
  int num_outside = 0;              ///< held points not inside an element (0 unless the pushes ran out)
  int num_pushes = 0;               ///< rounds of letting the outline out that were needed (lattice_push.hpp)
  /// The muscle's line of action, the chord of its centreline from
  /// INSERTION's end to ORIGIN's (unit), and its opposite: the directions
  /// out of the cage at ORIGIN and at INSERTION.
  Eigen::Vector3d origin_direction = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d insertion_direction = -Eigen::Vector3d::UnitZ();
  std::vector<std::string> warnings;
};

/// Cages `surface` (as embed::load_surface returns it, in cm).
/// @param[in] surface the loaded surface; every one of its vertices ends up inside the cage
/// @param[in] file named in errors and warnings
/// @param[in] options brick counts and margins
/// @throws InputError(file, 0, ...) for a surface that encloses no volume
/// @throws SolverError when no valid cage can be made (an element inverts)
Cage build_cage(const embed::TriangleMesh& surface, const std::string& file, const CageOptions& options = {});

}  // namespace myofem::cage
