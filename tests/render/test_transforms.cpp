// Camera and light transforms (render/transforms.hpp) and arrow geometry
// (render/arrow_mesh.hpp). Properties checked: the camera looks from the eye
// at the target, with up up and depth in [-1, 1] between the clip planes; the
// target projects to the image centre; the shadow box holds its sphere; bad
// cameras are rejected; an arrow mesh runs from tail to tip inside its head's
// radius, has unit normals that agree with its triangles' winding (the
// renderer culls by it), and its facet count follows its size on screen.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

#include "render/arrow_mesh.hpp"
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

TEST(ArrowMesh, RunsFromTailToTipWithinItsHead) {
  const Arrow arrow{Eigen::Vector3f(1.0f, -2.0f, 0.5f), Eigen::Vector3f(0.6f, 0.8f, 2.0f)};
  const Arrow zero_length{Eigen::Vector3f(0.0f, 0.0f, 0.0f), Eigen::Vector3f::Zero()};
  const float radius = 0.1f;
  const int num_sides = 10;
  const SurfaceMesh mesh = build_arrow_mesh({arrow, zero_length}, radius, {1.0f, 0.0f, 0.0f}, num_sides);
  ASSERT_EQ(mesh.positions.size(), static_cast<std::size_t>(6 * num_sides + 2));
  ASSERT_EQ(mesh.triangles.size(), static_cast<std::size_t>(3 * 5 * num_sides));
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  const ArrowShape shape = arrow_shape(radius, arrow.vector.norm());
  const Eigen::Vector3f axis = arrow.vector.normalized();
  float furthest = 0.0f;
  for (std::size_t vertex = 0; vertex < mesh.positions.size(); ++vertex) {
    const Eigen::Vector3f offset = mesh.positions[vertex] - arrow.origin;
    const float along = offset.dot(axis);
    EXPECT_GE(along, -1e-5f);
    EXPECT_LE(along, arrow.vector.norm() + 1e-5f);
    EXPECT_LE((offset - along * axis).norm(), shape.head_radius + 1e-5f);
    EXPECT_NEAR(mesh.normals[vertex].norm(), 1.0f, 1e-5f);
    furthest = std::max(furthest, along);
  }
  EXPECT_NEAR(furthest, arrow.vector.norm(), 1e-5f);
  // every triangle's winding agrees with its vertex normals
  for (std::size_t corner = 0; corner < mesh.triangles.size(); corner += 3) {
    const Eigen::Vector3f& a = mesh.positions[mesh.triangles[corner]];
    const Eigen::Vector3f& b = mesh.positions[mesh.triangles[corner + 1]];
    const Eigen::Vector3f& c = mesh.positions[mesh.triangles[corner + 2]];
    const Eigen::Vector3f normals = mesh.normals[mesh.triangles[corner]] + mesh.normals[mesh.triangles[corner + 1]] +
                                    mesh.normals[mesh.triangles[corner + 2]];
    EXPECT_GT((b - a).cross(c - a).dot(normals), 0.0f) << "triangle " << corner / 3;
  }
}

TEST(ArrowMesh, ShapeShrinksWithShortArrows) {
  const ArrowShape long_arrow = arrow_shape(0.1f, 10.0f);
  EXPECT_FLOAT_EQ(long_arrow.shaft_radius, 0.1f);
  EXPECT_FLOAT_EQ(long_arrow.head_radius, 0.2f);
  EXPECT_FLOAT_EQ(long_arrow.head_length, 0.6f);
  const ArrowShape short_arrow = arrow_shape(0.1f, 0.4f);
  EXPECT_FLOAT_EQ(short_arrow.head_length, 0.2f);
  EXPECT_LE(short_arrow.shaft_radius, short_arrow.head_radius);
}

TEST(ArrowMesh, FacetsFollowTheSizeOnScreen) {
  Camera camera = test_camera();
  const std::vector<Arrow> arrows{{camera.target.cast<float>(), Eigen::Vector3f(0.0f, 0.0f, 1.0f)}};
  const int far_sides = arrow_num_sides(arrows, 0.01f, camera, 720);
  EXPECT_EQ(far_sides, 8);
  const int near_sides = arrow_num_sides(arrows, 0.5f, camera, 720);
  EXPECT_EQ(near_sides, 24);
  const int middle_sides = arrow_num_sides(arrows, 0.05f, camera, 720);
  EXPECT_GE(middle_sides, far_sides);
  EXPECT_LE(middle_sides, near_sides);
  EXPECT_EQ(arrow_num_sides({}, 0.05f, camera, 720), 8);
}
