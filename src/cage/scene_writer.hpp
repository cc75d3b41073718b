#pragma once
/// @file scene_writer.hpp
/// The scene `myofem cage` writes beside the cage: complete, so that it
/// runs with no edit, and commented on every value, so that it is where a
/// user starts editing. A sag-then-contract clip like scenes/frog_sag.toml:
/// the paper's linear muscle scaled to this muscle's size (muscle_sizing.hpp),
/// held by tendons at ORIGIN and INSERTION along its line of action (and by
/// stiff ties to any attached bones), sagging under gravity across that
/// line, then activated from 1.5 s; the surface rides on the cage.

#include <string>
#include <vector>

#include "cage/cage_job.hpp"

namespace myofem::cage {

struct ScenePaths {
  /// The [mesh] table: file = deck (the deck written beside the scene), or,
  /// when empty, generator = "cage" with the job's surface and options.
  std::string deck;
  std::string surface;             ///< the muscle's surface, as the scene names it (relative to the scene)
  std::vector<std::string> bones;  ///< the bones' surfaces, likewise, one per attachment
  std::string title;               ///< what the header calls the muscle (the surface's file name)
};

/// Physical numbers of the scene, for the report and tests.
struct SceneNumbers {
  double max_isometric_force = 0.0;  ///< dyne
  double fiber_length = 0.0;         ///< cm (the surface's length along the centreline)
  double youngs_modulus = 0.0;       ///< dyne/cm^2
  double density = 0.0;              ///< g/cm^3 (the paper's, times surface volume / cage volume)
  double mass_damping = 0.0;         ///< 1/s
  double stiffness_damping = 0.0;    ///< s
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< cm/s^2
  double tendon_rest_length = 0.0;   ///< cm, of ORIGIN's and INSERTION's tendons
};

/// The numbers the scene uses for this muscle.
SceneNumbers scene_numbers(const CagedMuscle& muscle);

/// The scene's text.
std::string cage_scene(const CagedMuscle& muscle, const CageJob& job, const ScenePaths& paths);

/// A TOML basic string: quoted, with backslashes, quotes and control characters escaped.
std::string toml_string(const std::string& text);

}  // namespace myofem::cage
