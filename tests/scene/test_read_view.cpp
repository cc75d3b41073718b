// [camera], [[light]] and [render]: the look of the frames.

#include <gtest/gtest.h>

#include "scene/table_readers.hpp"
#include "table_fixture.hpp"

namespace {

using namespace myofem;
using namespace myofem::scene;
using namespace myofem::scene::testing;

TEST(ReadCamera, WhatIsGivenAndItsChecks) {
  const CameraSpec none = read_whole("", "[camera]", read_camera);
  EXPECT_FALSE(none.eye);
  EXPECT_EQ(none.fov_deg, CameraSpec{}.fov_deg);
  const CameraSpec c = read_whole("eye = [0.0, 1.0, 10.0]\ntarget = [0.0, 1.0, 0.0]\nfov_deg = 40.0", "[camera]", read_camera);
  EXPECT_EQ(*c.eye, Eigen::Vector3d(0.0, 1.0, 10.0));
  EXPECT_EQ(*c.target, Eigen::Vector3d(0.0, 1.0, 0.0));
  EXPECT_FALSE(c.up);
  EXPECT_EQ(c.fov_deg, 40.0);
  EXPECT_TRUE(fails_with(failure_of("fov_deg = 170.0", "[camera]", read_camera), 1, "must be below 170"));
  EXPECT_TRUE(fails_with(failure_of("eye = [0.0, 0.0, 1.0]\ntarget = [0.0, 0.0, 1.0]", "[camera]", read_camera), 1,
                         "eye: must differ from target"));
  EXPECT_TRUE(fails_with(failure_of("eye = [0.0, 0.0, 1.0]\ntarget = [0.0, 0.0, 0.0]\nup = [0.0, 0.0, 2.0]", "[camera]",
                                    read_camera),
                         3, "up: must not be parallel to the view direction"));
}

TEST(ReadLight, DirectionColourIntensityShadow) {
  const LightSpec l = read_whole("direction = [0.0, -1.0, 0.0]\ncolor = [1.0, 0.9, 0.8]\nintensity = 0.5\nshadow = false",
                                 "[[light]]", read_light);
  EXPECT_EQ(l.direction, Eigen::Vector3d(0.0, -1.0, 0.0));
  EXPECT_EQ(l.intensity, 0.5);
  EXPECT_FALSE(l.shadow);
  EXPECT_TRUE(fails_with(failure_of("direction = [0.0, 0.0, 0.0]", "[[light]]", read_light), 1, "must not be zero"));
  EXPECT_TRUE(fails_with(failure_of("intensity = -1.0", "[[light]]", read_light), 1, "intensity: must be >= 0"));
}

TEST(ReadRender, FramesAndTheirLook) {
  const RenderSpec defaults = read_whole("", "[render]", read_render);
  EXPECT_EQ(defaults.fps, RenderSpec{}.fps);
  EXPECT_FALSE(defaults.arrow_length);
  EXPECT_FALSE(defaults.mesh_surface);
  const RenderSpec r = read_whole(R"(fps = 24.0
width = 640
height = 360
msaa = 8
arrows = false
arrow_length = 0.3
arrow_scale = 1e-5
arrow_radius = 0.02
wireframe = true
mesh_surface = true
ground = false
ground_height = -2.0
background = [0.0, 0.0, 0.0]
)",
                                  "[render]", read_render);
  EXPECT_EQ(r.fps, 24.0);
  EXPECT_EQ(r.width, 640);
  EXPECT_EQ(r.height, 360);
  EXPECT_EQ(r.msaa, 8);
  EXPECT_FALSE(r.arrows);
  EXPECT_EQ(*r.arrow_length, 0.3);
  EXPECT_EQ(r.arrow_scale, 1e-5);
  EXPECT_EQ(*r.arrow_radius, 0.02);
  EXPECT_TRUE(r.wireframe);
  EXPECT_TRUE(*r.mesh_surface);
  EXPECT_FALSE(r.ground);
  EXPECT_EQ(*r.ground_height, -2.0);
  EXPECT_EQ(r.background, Eigen::Vector3d::Zero());
  EXPECT_TRUE(fails_with(failure_of("msaa = 3", "[render]", read_render), 1, "must be 1, 2, 4 or 8"));
  EXPECT_TRUE(fails_with(failure_of("width = 1\nheight = 9000", "[render]", read_render), 1, "width: must lie in 2..8192"));
  EXPECT_TRUE(fails_with(failure_of("fps = 0", "[render]", read_render), 1, "fps: must be > 0"));
  EXPECT_TRUE(fails_with(failure_of("arrow_scale = -1.0", "[render]", read_render), 1, "must be >= 0"));
}

}  // namespace
