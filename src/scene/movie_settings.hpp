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

#include "util/choices.hpp"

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
enum class ColorBy {
  none,           ///< the surface's own colour
  activation,     ///< a(t) on the muscle's elements, 0 elsewhere
  fiber_stretch,  ///< l / l0 of the fibers
  fiber_force,    ///< fiber tension / the fiber's F0
  von_mises,      ///< von Mises equivalent of the Cauchy stress, dyne/cm^2
  displacement,   ///< |u|, cm
};
constexpr auto choices_of(ColorBy) {
  using C = ColorBy;
  return Choices<C, 6>{{{{C::none, "none"},
                         {C::activation, "activation"},
                         {C::fiber_stretch, "fiber_stretch"},
                         {C::fiber_force, "fiber_force"},
                         {C::von_mises, "von_mises"},
                         {C::displacement, "displacement"}}}};
}

/// [render] color_map.
enum class ColorMap { viridis, magma, coolwarm };
constexpr auto choices_of(ColorMap) {
  using M = ColorMap;
  return Choices<M, 3>{{{{M::viridis, "viridis"}, {M::magma, "magma"}, {M::coolwarm, "coolwarm"}}}};
}

/// [render] overlay_plot: the column of `simulate` the overlay plots.
enum class OverlayPlot {
  force_dyn,        ///< the measured tendon group's force, dyne
  activation,       ///< a(t)
  elbow_angle_deg,  ///< the [joint]'s angle
  penetration_cm,   ///< the deepest penetration into a collider
  ux, uy, uz,       ///< the mean displacement over overlay_nset, cm
  none,             ///< no plot
};
constexpr auto choices_of(OverlayPlot) {
  using P = OverlayPlot;
  return Choices<P, 8>{{{{P::force_dyn, "force_dyn"},
                         {P::activation, "activation"},
                         {P::elbow_angle_deg, "elbow_angle_deg"},
                         {P::penetration_cm, "penetration_cm"},
                         {P::ux, "ux"},
                         {P::uy, "uy"},
                         {P::uz, "uz"},
                         {P::none, "none"}}}};
}

/// [render] keys of the field and its colour bar.
struct FieldSpec {
  ColorBy field = ColorBy::none;
  /// default: coolwarm (diverging, about 1) for fiber_stretch, viridis for the others
  std::optional<ColorMap> map;
  /// the values at the map's two ends; default: the field's range over the clip
  std::optional<std::array<double, 2>> range;
  bool color_bar = true;  ///< drawn whenever a field is
  int line = 0;           ///< of color_by (or [render]), for messages
};

/// [render] overlay keys: the time, the activation and a live plot.
struct OverlaySpec {
  bool enabled = false;
  /// the CSV column of `simulate` plotted against time; default force_dyn
  /// where a tendon measures the muscle force, else activation (else none)
  std::optional<OverlayPlot> plot;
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

}  // namespace myofem::scene
