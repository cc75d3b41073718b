#include "render/transforms.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

namespace myofem::render {

namespace {

constexpr double pi = 3.14159265358979323846;

// any unit vector not parallel to `direction` (unit), for an up vector
Eigen::Vector3d perpendicular_hint(const Eigen::Vector3d& direction) {
  return std::abs(direction.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
}

}  // namespace

Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d view = target - eye;
  if (!(view.norm() > 0.0)) throw std::invalid_argument("camera: eye and target coincide");
  const Eigen::Vector3d forward = view.normalized();
  const Eigen::Vector3d side_raw = forward.cross(up);
  if (!(side_raw.norm() > 1e-9 * up.norm()) || !(up.norm() > 0.0)) {
    throw std::invalid_argument("camera: up vector is zero or parallel to the view direction");
  }
  const Eigen::Vector3d side = side_raw.normalized();
  const Eigen::Vector3d true_up = side.cross(forward);
  // rows are the eye axes x = side, y = up, z = -forward
  Eigen::Matrix4d view_matrix = Eigen::Matrix4d::Identity();
  view_matrix.block<1, 3>(0, 0) = side.transpose();
  view_matrix.block<1, 3>(1, 0) = true_up.transpose();
  view_matrix.block<1, 3>(2, 0) = -forward.transpose();
  view_matrix(0, 3) = -side.dot(eye);
  view_matrix(1, 3) = -true_up.dot(eye);
  view_matrix(2, 3) = forward.dot(eye);
  return view_matrix;
}

Eigen::Matrix4d perspective(double fov_y_deg, double aspect, double near_plane, double far_plane) {
  if (!(fov_y_deg > 0.0 && fov_y_deg < 180.0)) throw std::invalid_argument("camera: fov_y_deg must be in (0, 180)");
  if (!(aspect > 0.0)) throw std::invalid_argument("camera: aspect ratio must be positive");
  if (!(near_plane > 0.0 && far_plane > near_plane)) {
    throw std::invalid_argument("camera: need 0 < near_plane < far_plane");
  }
  const double focal = 1.0 / std::tan(0.5 * fov_y_deg * pi / 180.0);
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = focal / aspect;
  projection(1, 1) = focal;
  projection(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  projection(2, 3) = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  projection(3, 2) = -1.0;
  return projection;
}

Eigen::Matrix4d orthographic(double left, double right, double bottom, double top, double near_plane,
                             double far_plane) {
  if (!(right != left && top != bottom && far_plane != near_plane)) {
    throw std::invalid_argument("orthographic: empty box");
  }
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  projection(0, 0) = 2.0 / (right - left);
  projection(1, 1) = 2.0 / (top - bottom);
  projection(2, 2) = -2.0 / (far_plane - near_plane);
  projection(0, 3) = -(right + left) / (right - left);
  projection(1, 3) = -(top + bottom) / (top - bottom);
  projection(2, 3) = -(far_plane + near_plane) / (far_plane - near_plane);
  return projection;
}

Eigen::Matrix4d view_projection(const Camera& camera, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("view_projection: image size must be positive");
  const double aspect = static_cast<double>(width) / height;
  return perspective(camera.fov_y_deg, aspect, camera.near_plane, camera.far_plane) *
         look_at(camera.eye, camera.target, camera.up);
}

Eigen::Vector2d project_to_pixel(const Camera& camera, int width, int height, const Eigen::Vector3d& point) {
  const Eigen::Vector4d clip = view_projection(camera, width, height) * point.homogeneous();
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return {0.5 * (ndc.x() + 1.0) * width, 0.5 * (1.0 - ndc.y()) * height};
}

Eigen::Matrix4d shadow_view_projection(const Eigen::Vector3d& direction, const Eigen::Vector3d& centre,
                                       double radius) {
  if (!(direction.norm() > 0.0)) throw std::invalid_argument("light: direction is zero");
  if (!(radius > 0.0)) throw std::invalid_argument("shadow_view_projection: radius must be positive");
  const Eigen::Vector3d forward = direction.normalized();
  // the light's eye sits two radii back, so the sphere spans depths [radius, 3 radius]
  const Eigen::Vector3d eye = centre - 2.0 * radius * forward;
  return orthographic(-radius, radius, -radius, radius, radius, 3.0 * radius) *
         look_at(eye, centre, perpendicular_hint(forward));
}

}  // namespace myofem::render
