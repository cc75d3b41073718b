#pragma once
/// @file camera_framing.hpp
/// The view `render` draws from. What the scene's [camera] (and [render]
/// ground_height) leaves out is chosen from the muscle's shape over the whole
/// clip, so that a scene written for another mesh shows its muscle without
/// hand-placing a camera: a three-quarter view from the side the muscle
/// bulges to, a little from above, its bounding box over the clip filling
/// most of the frame; bones and colliders are context (the frame may cut
/// them), and the ground is at the lowest point of everything.

#include <Eigen/Core>

#include "embed/surface_mesh.hpp"
#include "scene/scene.hpp"

namespace myofem::app {

struct View {
  Eigen::Vector3d eye;
  Eigen::Vector3d target;
  Eigen::Vector3d up;  ///< unit
  double fov_deg = 35.0;
  double ground_height = 0.0;  ///< cm along up
  double radius = 1.0;         ///< of the rest geometry's bounding sphere, cm (sizes default arrows)
};

/// What the default view frames (scene coordinates, cm; one point per row).
struct FramingGeometry {
  /// Every rest node and surface vertex: the scene's radius, and what is
  /// framed when the clip is not known.
  embed::SurfaceVertices rest;
  /// The muscle's points over the clip, frame after frame; empty: the clip is not known.
  embed::SurfaceVertices muscle;
  /// Rows of `muscle` per frame (0: not in frames).
  Eigen::Index points_per_frame = 0;
  /// For a camera that follows the muscle: the same points as it sees them,
  /// each frame's moved back by how far the camera has followed (empty: not following).
  embed::SurfaceVertices muscle_followed;
  /// The muscle at rest (its long axis, and what its bulge grows from).
  embed::SurfaceVertices muscle_rest;
  /// The props over the clip (bones, colliders): the ground goes below them,
  /// and the camera looks from where they hide the least of the muscle.
  embed::SurfaceVertices context;
  /// The props' triangles (rows of `context`).
  embed::SurfaceTriangles context_triangles;
  /// The direction the key light travels (zero: none).
  Eigen::Vector3d key_light = Eigen::Vector3d::Zero();
};

/// The angles of the default view.
inline constexpr double view_elevation_deg = 22.0;      ///< above the horizontal
inline constexpr double view_three_quarter_deg = 30.0;  ///< off the side view, about up
/// The share of the frame's width or height the muscle's box over the clip fills ...
inline constexpr double view_fill = 0.75;
/// ... or more, up to view_most_fill, where the muscle would span less than
/// view_least_span of the frame's width or height in some frame (it moves far for its size).
inline constexpr double view_least_span = 0.6;
inline constexpr double view_most_fill = 0.97;

/// The camera's up: as given, else against gravity, else +y. Unit.
Eigen::Vector3d view_up(const scene::Scene& scene);

/// The full view for an image of aspect width / height, where the scene does not say:
/// - direction: from the side of the muscle's long axis (for a muscle along
///   up: any horizontal side) where the props hide the least of it and its
///   bulge grows most over the clip (near ties: the side the key light
///   falls on), turned view_three_quarter_deg about up
///   (toward the end the props hide less of), view_elevation_deg above;
/// - eye and target: as near as the muscle's points over the clip fit into
///   view_fill of the frame (more, up to view_most_fill, until the muscle
///   spans view_least_span of it in every frame), centred (the target given:
///   centred on it; with [camera] orbit_deg_per_s: fitting at every angle of the orbit);
/// - ground: at the lowest point of the muscle over the clip and the props,
///   less 2% of the scene's radius.
/// Throws InputError at the [camera] line when the resolved eye is the target
/// or looks along up.
View frame_view(const scene::Scene& scene, const FramingGeometry& geometry, double aspect);

/// The view framing rest geometry alone (the clip not known): `points` are
/// the muscle, its rest shape and the scene's extent.
View frame_view(const scene::Scene& scene, const embed::SurfaceVertices& points, double aspect);

}  // namespace myofem::app
