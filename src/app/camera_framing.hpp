#pragma once
/// @file camera_framing.hpp
/// The view `render` draws from. What the scene's [camera] (and [render]
/// ground_height) leaves out is chosen from the rest geometry, so that a
/// scene written for another mesh shows its muscle without hand-placing a
/// camera: looked at from the side of its long axis, a little from above,
/// whole, with the ground below it.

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
  double radius = 1.0;         ///< of the framed points' bounding sphere, cm (sizes default arrows)
};

/// The camera's up: as given, else against gravity, else +y. Unit.
Eigen::Vector3d view_up(const scene::Scene& scene);

/// The full view for an image of aspect width / height, framing `points`
/// (the rest nodes and surface vertices, cm) where the scene does not say.
/// - target: the centre of the points' bounding box;
/// - eye: from the side of the points' longest horizontal extent, 20 degrees
///   above the horizontal, far enough that their bounding sphere fits the
///   field of view in both directions;
/// - ground: half the sphere's radius below the lowest point.
/// Throws InputError at the [camera] line when the resolved eye is the target
/// or looks along up.
View frame_view(const scene::Scene& scene, const embed::SurfaceVertices& points, double aspect);

}  // namespace myofem::app
