// Camera and light transforms (render/transforms.hpp). Properties checked:
// the camera looks from the eye at the target, with up up and depth in
// [-1, 1] between the clip planes; the target projects to the image centre;
// the shadow box holds its sphere; bad cameras are rejected.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

#include "render/transforms.hpp"

using namespace myofem::render;

namespace {

Eigen::Vector3d transform_point(const Eigen::Matrix4d& matrix, const Eigen::Vector3d& point) {
  const Eigen::Vector4d result = matrix * point.homogeneous();
  return result.head<3>() / result.w();
}

Camera test_camera() {
  Camera camera;
  camera.eye = {3.0, -7.0, 4.0};
  camera.target = {0.5, 1.0, 1.5};
  camera.up = {0.0, 0.0, 1.0};
  camera.fov_y_deg = 40.0;
  camera.near_plane = 0.5;
  camera.far_plane = 50.0;
  return camera;
}

}  // namespace

TEST(Transforms, LookAtPutsTheEyeAtTheOriginLookingDownMinusZ) {
  const Camera camera = test_camera();
  const Eigen::Matrix4d view = look_at(camera.eye, camera.target, camera.up);
  EXPECT_LT(transform_point(view, camera.eye).norm(), 1e-12);
  const Eigen::Vector3d target = transform_point(view, camera.target);
  EXPECT_NEAR(target.x(), 0.0, 1e-12);
  EXPECT_NEAR(target.y(), 0.0, 1e-12);
  EXPECT_NEAR(target.z(), -(camera.target - camera.eye).norm(), 1e-12);
  // a point above the target is up in eye space; the rotation part is orthonormal
  EXPECT_GT(transform_point(view, camera.target + Eigen::Vector3d::UnitZ()).y(), 0.0);
  const Eigen::Matrix3d rotation = view.topLeftCorner<3, 3>();
  EXPECT_LT((rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(Transforms, PerspectiveMapsTheClipPlanesToMinusOneAndOne) {
  const Eigen::Matrix4d projection = perspective(40.0, 1.5, 0.5, 50.0);
  EXPECT_NEAR(transform_point(projection, {0.0, 0.0, -0.5}).z(), -1.0, 1e-12);
  EXPECT_NEAR(transform_point(projection, {0.0, 0.0, -50.0}).z(), 1.0, 1e-12);
  // the top of the field of view at distance 2 is y = 1
  const double top = 2.0 * std::tan(20.0 * M_PI / 180.0);
  EXPECT_NEAR(transform_point(projection, {0.0, top, -2.0}).y(), 1.0, 1e-12);
  EXPECT_NEAR(transform_point(projection, {1.5 * top, 0.0, -2.0}).x(), 1.0, 1e-12);
}

TEST(Transforms, TargetProjectsToTheImageCentre) {
  const Camera camera = test_camera();
  const Eigen::Vector2d centre = project_to_pixel(camera, 640, 360, camera.target);
  EXPECT_NEAR(centre.x(), 320.0, 1e-9);
  EXPECT_NEAR(centre.y(), 180.0, 1e-9);
  // image y grows downward
  EXPECT_LT(project_to_pixel(camera, 640, 360, camera.target + Eigen::Vector3d::UnitZ()).y(), 180.0);
}

TEST(Transforms, RejectsDegenerateCameras) {
  const Camera camera = test_camera();
  EXPECT_THROW(look_at(camera.eye, camera.eye, camera.up), std::invalid_argument);
  EXPECT_THROW(look_at(camera.eye, camera.target, camera.target - camera.eye), std::invalid_argument);
  EXPECT_THROW(perspective(0.0, 1.0, 0.1, 10.0), std::invalid_argument);
  EXPECT_THROW(perspective(40.0, 1.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(view_projection(camera, 0, 10), std::invalid_argument);
}

TEST(Transforms, ShadowBoxHoldsItsSphere) {
  const Eigen::Vector3d centre(1.0, 2.0, 3.0);
  const double radius = 2.5;
  for (const Eigen::Vector3d& direction :
       {Eigen::Vector3d(0.0, 0.0, -1.0), Eigen::Vector3d(0.5, 0.7, -1.0), Eigen::Vector3d(1.0, 0.0, 0.0)}) {
    const Eigen::Matrix4d matrix = shadow_view_projection(direction, centre, radius);
    EXPECT_LT(transform_point(matrix, centre).head<2>().norm(), 1e-12);
    EXPECT_NEAR(transform_point(matrix, centre).z(), 0.0, 1e-12);
    // the near end of the sphere (toward the light) is at depth -1, the far end at +1
    EXPECT_NEAR(transform_point(matrix, centre - radius * direction.normalized()).z(), -1.0, 1e-12);
    EXPECT_NEAR(transform_point(matrix, centre + radius * direction.normalized()).z(), 1.0, 1e-12);
    for (int axis = 0; axis < 3; ++axis) {
      for (const double sign : {-1.0, 1.0}) {
        const Eigen::Vector3d ndc = transform_point(matrix, centre + sign * radius * Eigen::Vector3d::Unit(axis));
        EXPECT_LE(ndc.cwiseAbs().maxCoeff(), 1.0 + 1e-12);
      }
    }
  }
}
