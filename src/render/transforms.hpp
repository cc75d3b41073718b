#pragma once
/// @file transforms.hpp
/// The camera and light transforms of the renderer, as pure functions in
/// double precision (the renderer hands them to GL as float). OpenGL
/// conventions: right-handed eye space looking down -z, clip space with
/// normalised device coordinates in [-1, 1]^3.

#include <Eigen/Core>

#include "render/frame.hpp"

namespace myofem::render {

/// The world-to-eye transform of a camera at `eye` looking at `target`.
/// Throws std::invalid_argument when eye == target or `up` is parallel to the
/// view direction.
/// @param[in] eye, target points, cm
/// @param[in] up any vector not parallel to target - eye
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up);

/// The perspective projection (as glFrustum/gluPerspective).
/// Throws std::invalid_argument unless 0 < fov_y_deg < 180, aspect > 0 and
/// 0 < near_plane < far_plane.
/// @param[in] fov_y_deg vertical field of view, degrees
/// @param[in] aspect width / height
/// @param[in] near_plane, far_plane clip distances, cm
Eigen::Matrix4d perspective(double fov_y_deg, double aspect, double near_plane, double far_plane);

/// The orthographic projection of the eye-space box
/// [left, right] x [bottom, top] x [-far_plane, -near_plane] (as glOrtho).
Eigen::Matrix4d orthographic(double left, double right, double bottom, double top, double near_plane,
                             double far_plane);

/// perspective * look_at for an image of width x height pixels.
Eigen::Matrix4d view_projection(const Camera& camera, int width, int height);

/// Where a world point shows in the image: pixel coordinates with x to the
/// right and y down from the top edge, so pixel (i, j) of an RgbImage covers
/// [i, i+1) x [j, j+1). The point must be in front of the camera.
/// @param[in] point world position, cm
Eigen::Vector2d project_to_pixel(const Camera& camera, int width, int height, const Eigen::Vector3d& point);

/// The view-projection of a directional light's shadow map: an orthographic
/// box looking along `direction` that just holds the sphere (centre, radius),
/// its near face tangent to the sphere.
/// @param[in] direction the direction the light travels, need not be unit
/// @param[in] centre, radius bounding sphere of the shadow casters, cm
Eigen::Matrix4d shadow_view_projection(const Eigen::Vector3d& direction, const Eigen::Vector3d& centre,
                                       double radius);

}  // namespace myofem::render
