#include "app/camera_framing.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "util/errors.hpp"

namespace myofem::app {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double elevation_deg = 20.0;
constexpr double fit_margin = 1.1;  // of the distance that just fits the sphere

/// A horizontal unit vector perpendicular to the points' longest horizontal
/// extent, signed so that its first clearly non-zero component is positive.
Eigen::Vector3d side_of(const embed::SurfaceVertices& points, const Eigen::Vector3d& centre, const Eigen::Vector3d& up) {
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    Eigen::Vector3d q = points.row(i).transpose() - centre;
    q -= q.dot(up) * up;
    spread += q * q.transpose();
  }
  Eigen::Vector3d along;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(spread);
  if (eigen.eigenvalues()(2) > 1e-12 * (1.0 + spread.trace())) {
    along = eigen.eigenvectors().col(2);
  } else {  // a vertical line or a point: any horizontal direction, the world axis least along up
    Eigen::Index axis = 0;
    up.cwiseAbs().minCoeff(&axis);
    along = Eigen::Vector3d::Unit(axis) - up(axis) * up;
  }
  Eigen::Vector3d side = up.cross(along).normalized();
  for (int d = 0; d < 3; ++d)
    if (std::abs(side(d)) > 1e-6) {
      if (side(d) < 0.0) side = -side;
      break;
    }
  return side;
}

}  // namespace

Eigen::Vector3d view_up(const scene::Scene& scene) {
  if (scene.camera.up) return scene.camera.up->normalized();
  if (scene.gravity.norm() > 0.0) return -scene.gravity.normalized();
  return Eigen::Vector3d::UnitY();
}

View frame_view(const scene::Scene& scene, const embed::SurfaceVertices& points, double aspect) {
  const scene::CameraSpec& camera = scene.camera;
  View view;
  view.up = view_up(scene);
  view.fov_deg = camera.fov_deg;

  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  if (points.rows() > 0) {
    lo = points.colwise().minCoeff().transpose();
    hi = points.colwise().maxCoeff().transpose();
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * (hi - lo).norm(), 1e-3);

  view.radius = radius;
  view.target = camera.target.value_or(centre);
  if (camera.eye) {
    view.eye = *camera.eye;
  } else {
    const double elevation = elevation_deg * pi / 180.0;
    const Eigen::Vector3d direction =
        std::cos(elevation) * side_of(points, centre, view.up) + std::sin(elevation) * view.up;
    const double half_height = 0.5 * camera.fov_deg * pi / 180.0;
    const double half_width = std::atan(std::tan(half_height) * aspect);
    const double reach = radius + (view.target - centre).norm();  // the sphere as seen around the target
    view.eye = view.target + fit_margin * reach / std::sin(std::min(half_height, half_width)) * direction;
  }
  const Eigen::Vector3d look = view.target - view.eye;
  if (look.norm() < 1e-9)
    throw InputError(scene.file, camera.line, "[camera] eye: must differ from target (" +
                                                  std::string(camera.target ? "given" : "the centre of the mesh") + ")");
  if (view.up.cross(look).norm() < 1e-9 * look.norm())
    throw InputError(scene.file, camera.line, "[camera] up: must not be parallel to the view direction");

  if (scene.render.ground_height) {
    view.ground_height = *scene.render.ground_height;
  } else {
    double lowest = points.rows() > 0 ? (points * view.up).minCoeff() : 0.0;
    view.ground_height = lowest - 0.5 * radius;
  }
  return view;
}

}  // namespace myofem::app
