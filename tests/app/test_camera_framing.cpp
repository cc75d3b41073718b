// The view render draws from when the scene's [camera] leaves parts out: the
// rest geometry framed whole, from the side of its long axis, above the
// ground; what the scene gives is kept as given. Through the command: a scene
// with no surface and no camera shows its mesh, shaded, in the middle of the
// frame.

#include "app/camera_framing.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <array>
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

TEST(CameraFraming, LeftOutTheMeshIsFramedFromTheSideOfItsLongAxis) {
  struct Case {
    Eigen::Vector3d gravity, lo, hi, long_axis;
  };
  for (const Case& c : {Case{{0.0, -980.0, 0.0}, {-0.5, -0.5, 0.0}, {0.5, 0.5, 6.0}, Eigen::Vector3d::UnitZ()},
                        Case{{0.0, 0.0, -980.0}, {10.0, 3.0, -2.0}, {40.0, 7.0, 2.0}, Eigen::Vector3d::UnitX()},
                        Case{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {2.0, 20.0, 3.0}, Eigen::Vector3d::UnitY()}}) {
    scene::Scene scene;
    scene.gravity = c.gravity;
    const embed::SurfaceVertices corners = box_corners(c.lo, c.hi);
    for (auto [width, height] : {std::pair{1280, 720}, std::pair{480, 800}}) {
      const app::View view = app::frame_view(scene, corners, static_cast<double>(width) / height);
      const Eigen::Vector3d up = c.gravity.norm() > 0.0 ? Eigen::Vector3d(-c.gravity.normalized()) : Eigen::Vector3d::UnitY();
      EXPECT_TRUE(view.up.isApprox(up)) << view.up.transpose();
      EXPECT_TRUE(view.target.isApprox(0.5 * (c.lo + c.hi))) << view.target.transpose();
      const Eigen::Vector3d look = (view.eye - view.target).normalized();
      if (c.gravity.norm() > 0.0) {
        EXPECT_NEAR(look.dot(c.long_axis), 0.0, 1e-9) << "not seen from the side";
        EXPECT_GT(look.dot(up), 0.1) << "not seen from above";
      }
      expect_all_in_image(view, corners, width, height);
      EXPECT_LT(view.ground_height, (corners * view.up).minCoeff());
      EXPECT_NEAR(view.radius, 0.5 * (c.hi - c.lo).norm(), 1e-12);  // the default arrows' scale
    }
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
