// Arrow geometry (render/arrow_mesh.hpp). Properties checked: an arrow mesh
// runs from tail to tip inside its head's radius, has unit normals that agree
// with its triangles' winding (the renderer culls by it), leaves out
// zero-length arrows; the head shrinks for short arrows; the facet count
// follows the arrows' size on screen.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <vector>

#include "render/arrow_mesh.hpp"

using namespace myofem::render;

namespace {

Camera test_camera() {
  Camera camera;
  camera.eye = {3.0, -7.0, 4.0};
  camera.target = {0.5, 1.0, 1.5};
  camera.fov_y_deg = 40.0;
  return camera;
}

}  // namespace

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
