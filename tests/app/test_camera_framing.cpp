// The view render draws from when the scene's [camera] leaves parts out: the
// muscle's box over the clip filling the frame, three-quarter from the side
// it bulges to and the props hide least of, above the ground; an orbit fits
// at every angle; what the scene gives is kept as given. Through the command: a scene
// with no surface and no camera shows its mesh, shaded, in the middle of the
// frame.

#include "app/camera_framing.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <fstream>
#include <vector>

#include "render/transforms.hpp"
#include "run_command.hpp"
#include "short_clip.hpp"
#include "util/errors.hpp"

using namespace myofem;
namespace fs = std::filesystem;

namespace {

/// The 8 corners of the box lo..hi, one per row.
embed::SurfaceVertices box_corners(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  embed::SurfaceVertices corners(8, 3);
  for (int i = 0; i < 8; ++i)
    corners.row(i) << (i & 1 ? hi : lo).x(), (i & 2 ? hi : lo).y(), (i & 4 ? hi : lo).z();
  return corners;
}

void expect_all_in_image(const app::View& view, const embed::SurfaceVertices& points, int width, int height) {
  render::Camera camera;
  camera.eye = view.eye;
  camera.target = view.target;
  camera.up = view.up;
  camera.fov_y_deg = view.fov_deg;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector2d pixel = render::project_to_pixel(camera, width, height, points.row(i).transpose());
    EXPECT_GT(pixel.x(), 0.0) << "corner " << i << " at " << width << "x" << height;
    EXPECT_LT(pixel.x(), width) << "corner " << i << " at " << width << "x" << height;
    EXPECT_GT(pixel.y(), 0.0) << "corner " << i << " at " << width << "x" << height;
    EXPECT_LT(pixel.y(), height) << "corner " << i << " at " << width << "x" << height;
  }
}

/// The RGB pixel at (x, y) of a PNG, 0..255.
std::array<int, 3> pixel_at(const std::string& path, int x, int y) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_file(&image, path.c_str())) << path;
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr));
  const std::size_t at = 3 * (static_cast<std::size_t>(y) * image.width + x);
  png_image_free(&image);
  return {pixels[at], pixels[at + 1], pixels[at + 2]};
}

}  // namespace

TEST(CameraFraming, WhatTheSceneGivesIsKept) {
  scene::Scene scene;
  scene.gravity = {0.0, -980.0, 0.0};
  scene.camera.eye = Eigen::Vector3d(13.0, 2.5, 3.0);
  scene.camera.target = Eigen::Vector3d(0.0, -0.4, 3.0);
  scene.camera.up = Eigen::Vector3d(0.0, 2.0, 0.0);
  scene.camera.fov_deg = 38.0;
  scene.render.ground_height = -2.0;
  const app::View view = app::frame_view(scene, box_corners({-0.5, -0.5, 0.0}, {0.5, 0.5, 6.0}), 16.0 / 9.0);
  EXPECT_EQ(view.eye, *scene.camera.eye);
  EXPECT_EQ(view.target, *scene.camera.target);
  EXPECT_EQ(view.up, Eigen::Vector3d(0.0, 1.0, 0.0));
  EXPECT_EQ(view.fov_deg, 38.0);
  EXPECT_EQ(view.ground_height, -2.0);
}

/// The points' extent in normalised device coordinates seen by the view: (x0, x1, y0, y1).
std::array<double, 4> ndc_extent(const app::View& view, const embed::SurfaceVertices& points, double aspect) {
  const Eigen::Vector3d forward = (view.target - view.eye).normalized();
  const Eigen::Vector3d right = forward.cross(view.up).normalized(), up = right.cross(forward);
  const double half_height = 0.5 * view.fov_deg * M_PI / 180.0, tan_w = std::tan(half_height) * aspect;
  std::array<double, 4> e{1e9, -1e9, 1e9, -1e9};
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector3d q = points.row(i).transpose() - view.eye;
    const double x = q.dot(right) / q.dot(forward) / tan_w, y = q.dot(up) / q.dot(forward) / std::tan(half_height);
    e = {std::min(e[0], x), std::max(e[1], x), std::min(e[2], y), std::max(e[3], y)};
  }
  return e;
}

TEST(CameraFraming, LeftOutTheMuscleIsFramedThreeQuarterFromASideFillingTheFrame) {
  struct Case {
    Eigen::Vector3d gravity, lo, hi, long_axis;
  };
  for (const Case& c : {Case{{0.0, -980.0, 0.0}, {-0.5, -0.5, 0.0}, {0.5, 0.5, 6.0}, Eigen::Vector3d::UnitZ()},
                        Case{{0.0, 0.0, -980.0}, {10.0, 3.0, -2.0}, {40.0, 7.0, 2.0}, Eigen::Vector3d::UnitX()}}) {
    scene::Scene scene;
    scene.gravity = c.gravity;
    const embed::SurfaceVertices corners = box_corners(c.lo, c.hi);
    for (auto [width, height] : {std::pair{1280, 720}, std::pair{480, 800}}) {
      const double aspect = static_cast<double>(width) / height;
      const app::View view = app::frame_view(scene, corners, aspect);
      const Eigen::Vector3d up = -c.gravity.normalized();
      EXPECT_TRUE(view.up.isApprox(up)) << view.up.transpose();
      const Eigen::Vector3d look = (view.eye - view.target).normalized();
      // elevated, and turned off the side view (perpendicular to the long axis) by the three-quarter angle
      EXPECT_NEAR(std::asin(look.dot(up)) * 180.0 / M_PI, app::view_elevation_deg, 1e-9);
      const Eigen::Vector3d horizontal = (look - look.dot(up) * up).normalized();
      EXPECT_NEAR(std::asin(std::abs(horizontal.dot(c.long_axis))) * 180.0 / M_PI, app::view_three_quarter_deg, 1e-9);
      // inside the image, the binding dimension filled to view_fill (a box spans enough of it in every frame)
      expect_all_in_image(view, corners, width, height);
      const std::array<double, 4> e = ndc_extent(view, corners, aspect);
      EXPECT_NEAR(std::max({-e[0], e[1], -e[2], e[3]}), app::view_fill, 1e-9);
      EXPECT_NEAR(e[0] + e[1], 0.0, 1e-9) << "not centred across";
      EXPECT_LT(view.ground_height, (corners * view.up).minCoeff());
      EXPECT_NEAR(view.radius, 0.5 * (c.hi - c.lo).norm(), 1e-12);  // the default arrows' scale
    }
  }
}

TEST(CameraFraming, TheCameraLooksFromTheSideTheMuscleBulgesTo) {
  // a muscle along z (up y) whose belly grows toward -x over the clip, +x for the mirror
  for (const double side : {-1.0, 1.0}) {
    scene::Scene scene;
    scene.gravity = {0.0, -980.0, 0.0};
    app::FramingGeometry geometry;
    geometry.muscle_rest = box_corners({-0.5, -0.5, 0.0}, {0.5, 0.5, 6.0});
    geometry.rest = geometry.muscle_rest;
    embed::SurfaceVertices bulged = geometry.muscle_rest;
    for (Eigen::Index i = 0; i < bulged.rows(); ++i)
      if (bulged(i, 0) * side > 0.0) bulged(i, 0) *= 2.0;
    geometry.muscle.resize(16, 3);
    geometry.muscle << geometry.muscle_rest, bulged;
    geometry.points_per_frame = 8;
    const app::View view = app::frame_view(scene, geometry, 16.0 / 9.0);
    EXPECT_GT(side * (view.eye - view.target).x(), 0.0) << "eye at " << view.eye.transpose();
  }
}

TEST(CameraFraming, TheCameraLooksFromWhereThePropsHideLeastOfTheMuscle) {
  // a vertical muscle (along up) with a wall of a prop on its +x side: the camera goes round it
  scene::Scene scene;
  scene.gravity = {0.0, -980.0, 0.0};
  app::FramingGeometry geometry;
  geometry.muscle_rest = box_corners({-0.5, 0.0, -0.5}, {0.5, 10.0, 0.5});
  geometry.rest = geometry.muscle_rest;
  geometry.muscle = geometry.muscle_rest;
  geometry.points_per_frame = 8;
  geometry.context.resize(4, 3);
  geometry.context << 1.5, -2.0, -6.0, 1.5, 12.0, -6.0, 1.5, 12.0, 6.0, 1.5, -2.0, 6.0;
  geometry.context_triangles.resize(2, 3);
  geometry.context_triangles << 0, 1, 2, 0, 2, 3;
  const app::View view = app::frame_view(scene, geometry, 16.0 / 9.0);
  EXPECT_LT((view.eye - view.target).x(), 0.0) << "eye at " << view.eye.transpose();
}

TEST(CameraFraming, AMuscleMovingFarForItsSizeIsFramedTighter) {
  // a 6 cm muscle that travels 8 cm down during the clip: at view_fill of its box it would span
  // less than view_least_span; the box fills more (up to view_most_fill)
  scene::Scene scene;
  scene.gravity = {0.0, -980.0, 0.0};
  app::FramingGeometry geometry;
  geometry.muscle_rest = box_corners({-0.5, -0.5, 0.0}, {0.5, 0.5, 6.0});
  geometry.rest = geometry.muscle_rest;
  geometry.muscle.resize(16, 3);
  geometry.muscle << geometry.muscle_rest, box_corners({-0.5, -8.5, 0.0}, {0.5, -7.5, 6.0});
  geometry.points_per_frame = 8;
  const double aspect = 16.0 / 9.0;
  const app::View view = app::frame_view(scene, geometry, aspect);
  const std::array<double, 4> all = ndc_extent(view, geometry.muscle, aspect);
  EXPECT_GT(std::max({-all[0], all[1], -all[2], all[3]}), app::view_fill + 0.01);
  EXPECT_LE(std::max({-all[0], all[1], -all[2], all[3]}), app::view_most_fill + 1e-9);
}

TEST(CameraFraming, AnOrbitFitsTheMuscleAtEveryAngle) {
  scene::Scene scene;
  scene.gravity = {0.0, -980.0, 0.0};
  scene.camera.motion.orbit_deg_per_s = 30.0;
  const embed::SurfaceVertices corners = box_corners({-0.5, -0.5, 0.0}, {0.5, 0.5, 6.0});
  const app::View view = app::frame_view(scene, corners, 16.0 / 9.0);
  EXPECT_TRUE(view.target.isApprox(Eigen::Vector3d(0.0, 0.0, 3.0))) << "the orbit's centre: the muscle's";
  for (int k = 0; k < 12; ++k) {
    app::View turned = view;
    turned.eye = view.target + Eigen::AngleAxisd(2.0 * M_PI * k / 12, view.up) * (view.eye - view.target);
    expect_all_in_image(turned, corners, 1280, 720);
  }
}

TEST(CameraFraming, AnEyeAtTheMeshCentreIsAnInputErrorAtTheCameraLine) {
  scene::Scene scene;
  scene.file = "scene.toml";
  scene.camera.eye = Eigen::Vector3d(0.0, 0.0, 3.0);
  scene.camera.line = 7;
  try {
    app::frame_view(scene, box_corners({-0.5, -0.5, 0.0}, {0.5, 0.5, 6.0}), 1.0);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "scene.toml");
    EXPECT_EQ(e.where().line, 7);
    EXPECT_NE(std::string(e.what()).find("eye: must differ from target"), std::string::npos) << e.what();
  }
}

TEST(CameraFraming, ASceneWithoutSurfaceOrCameraShowsItsMesh) {
  const myofem::testing::ScratchDir dir("camera_framing");
  const std::string scene_text =
      "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 4.0]\ndivisions = [1, 1, 2]\n"
      "[material]\nyoungs_modulus = 1e6\npoisson_ratio = 0.3\ndensity = 1.0\n"
      "[gravity]\nacceleration = [0.0, 0.0, -980.0]\n[[fixed]]\nnset = \"ZMIN\"\n"
      "[simulation]\nduration = 0.01\noutput_interval = 0.01\n[render]\nfps = 100.0\narrows = false\n";
  for (bool drawn : {true, false}) {
    const fs::path scene = dir.path() / (drawn ? "mesh.toml" : "bare.toml");
    std::ofstream(scene) << scene_text << (drawn ? "" : "mesh_surface = false\n");
    const fs::path out = dir.path() / (drawn ? "mesh" : "bare");
    const auto r = myofem::testing::run_myofem("render " + myofem::testing::quoted(scene) + " -o " + myofem::testing::quoted(out) +
                                           " --size 64x48 --frames 0:1",
                                       dir.path().string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // the middle of the frame: the mesh's default colour (0.78, 0.30, 0.26), shaded
    const std::array<int, 3> rgb = pixel_at((out / "frame_0000.png").string(), 32, 24);
    const bool reddish = rgb[0] > rgb[1] + 40 && rgb[0] > rgb[2] + 40;
    EXPECT_EQ(reddish, drawn) << "rgb " << rgb[0] << " " << rgb[1] << " " << rgb[2];
  }
}
