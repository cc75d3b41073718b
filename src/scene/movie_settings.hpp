#pragma once
/// @file movie_settings.hpp
/// What a scene says about how its movie looks beyond the camera's pose and
/// the lights: camera moves ([camera] orbit and follow, [[camera_key]]),
/// a field on the muscle's surface with its colour bar, and the overlay of
/// text and a live plot ([render] keys). Render-only: none of it enters the
/// trajectory cache's fingerprint, so a cached clip can be re-rendered with
/// other settings.

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>

namespace myofem::scene {

/// [camera] moves on top of its pose (or of the [[camera_key]] path).
struct CameraMotion {
  /// degrees per second the eye turns about the up axis through the target
  /// (the muscle's centre by default), right-handed about up; 0 = none
  double orbit_deg_per_s = 0.0;
  /// the target (and the eye with it) follows the muscle's centre
  bool follow = false;
  /// s: the lag of a first-order filter on the followed centre; 0 follows rigidly
  double follow_time_constant = 0.5;
};

/// A [[camera_key]]: the camera at one time of the clip. What it leaves out
/// is the [camera]'s (as resolved by the default framing) at that key.
struct CameraKey {
  double time = 0.0;  ///< s
  std::optional<Eigen::Vector3d> eye;
  std::optional<Eigen::Vector3d> target;
  std::optional<Eigen::Vector3d> up;
  std::optional<double> fov_deg;
  int line = 0;  ///< of the key in the scene, for messages
};

/// [render] color_by: the field drawn on the muscle's surface.
enum class SurfaceField {
  none,           ///< the surface's own colour
  activation,     ///< a(t) on the muscle's elements, 0 elsewhere
  fiber_stretch,  ///< l / l0 of the fibers
  fiber_force,    ///< fiber tension / the fiber's F0
  von_mises,      ///< von Mises equivalent of the Cauchy stress, dyne/cm^2
  displacement,   ///< |u|, cm
};

/// [render] color_map.
enum class ColorMapName { viridis, magma, coolwarm };

/// [render] keys of the field and its colour bar.
struct FieldSpec {
  SurfaceField field = SurfaceField::none;
  /// default: coolwarm (diverging, about 1) for fiber_stretch, viridis for the others
  std::optional<ColorMapName> map;
  /// the values at the map's two ends; default: the field's range over the clip
  std::optional<std::array<double, 2>> range;
  bool color_bar = true;  ///< drawn whenever a field is
  int line = 0;           ///< of color_by (or [render]), for messages
};

/// [render] overlay keys: the time, the activation and a live plot.
struct OverlaySpec {
  bool enabled = false;
  /// the CSV column of `simulate` plotted against time: "force_dyn",
  /// "activation", "elbow_angle_deg", "penetration_cm", "ux", "uy", "uz"
  /// (the last three: the mean over overlay_nset), or "none"; default
  /// force_dyn where a tendon measures the muscle force, else activation
  std::string plot;
  std::string nset;  ///< for ux, uy, uz
  int line = 0;      ///< of overlay_plot (or [render]), for messages
};

/// The surfaces' look beyond their colours.
struct ShadingSpec {
  /// weight of the anisotropic highlight along the fibers on the surfaces
  /// that ride on the muscle (0: none)
  double fiber_highlight = 0.35;
  bool contact_shadow = true;  ///< a soft dark patch where things come near the ground
};

/// The name of a field as written in a scene ("fiber_stretch").
const char* field_name(SurfaceField field);
/// The field of that name, or nullopt.
std::optional<SurfaceField> parse_field(const std::string& name);
/// The map of that name, or nullopt.
std::optional<ColorMapName> parse_color_map(const std::string& name);

}  // namespace myofem::scene
