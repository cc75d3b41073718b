#pragma once
/// @file cage_job.hpp
/// What `myofem cage` (and a scene's [mesh] generator = "cage") asks for,
/// and doing it: the surface loaded in its unit, caged, and the bones'
/// attachments found, each a node set of the cage.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "cage/bone_attachment.hpp"
#include "cage/cage_builder.hpp"
#include "embed/surface_mesh.hpp"

namespace myofem::cage {

/// A length unit of a surface file, and its factor to cm.
struct LengthUnit {
  std::string name = "cm";  ///< "mm", "cm" or "m"
  double to_cm = 1.0;
};
/// @throws InputError(where, 0, ...) for anything but mm, cm and m
LengthUnit length_unit(const std::string& name, const std::string& where);

/// An --attach BONE[:DIST].
struct AttachmentSpec {
  std::string file;
  std::optional<double> distance;  ///< cm; default default_attach_distance
};

struct CageJob {
  std::string surface;            ///< the muscle's surface file (any format assimp reads)
  LengthUnit unit;                ///< of the surface and the bones
  CageOptions options;            ///< bricks, margins
  std::optional<Eigen::Vector3d> fiber_direction;  ///< a world direction for the fibers (pennate muscles)
  std::vector<AttachmentSpec> attachments;
};

/// The default attachment distance: a fifth of the cage's mean section
/// width (the mean over its levels of the larger side of each section's box).
double default_attach_distance(const Cage& cage);

/// Parsers of the command line's option values; each throws InputError
/// naming `option` with what is expected.
Eigen::Vector3i parse_bricks(const std::string& text, const std::string& option);        ///< "AxBxC"
Eigen::Vector3d parse_direction(const std::string& text, const std::string& option);     ///< "x,y,z", not zero
AttachmentSpec parse_attachment(const std::string& text, const std::string& option);     ///< "FILE[:DIST]"
/// Brick counts in range (1..max_bricks_across, 1..max_bricks_along).
void check_bricks(const Eigen::Vector3i& bricks, const std::string& where, int line = 0);

struct CagedMuscle {
  embed::TriangleMesh surface;          ///< as loaded, cm
  Cage cage;                            ///< its mesh carries the bones' node sets too
  std::vector<BoneAttachment> bones;
  std::vector<embed::TriangleMesh> bone_surfaces;  ///< cm, as loaded
  /// With a fiber direction: the mean angle between it and the natural
  /// direction each brick's fibers then run along (the pennation the
  /// scene's force takes), deg.
  double fiber_angle_deg = 0.0;
  double seconds = 0.0;                 ///< loading and caging, wall clock
};

/// Loads, cages and attaches.
/// @throws InputError for an unreadable or refused surface (named by its
///   file), a bone file that cannot be read or that no cage node is near
/// @throws SolverError when no valid cage can be made
CagedMuscle run_cage_job(const CageJob& job);

}  // namespace myofem::cage
