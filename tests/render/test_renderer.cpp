// The off-screen renderer (render/renderer.hpp) on a red cube standing on the
// ground under one white key light. Properties checked, at pixels located by
// projecting world points with the frame's camera: the OSMesa context is a
// GL 4.5 (or 3.3) core context on llvmpipe; the cube shows red where it is and
// the background shows elsewhere; its shadow darkens the ground; an arrow
// shows where it projects; geometry below the ground is hidden by it; the same
// frame gives the same bytes, also after other frames; without multisampling
// the same scene draws; malformed frames and bad shader files are reported,
// naming the file.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "render/osmesa_context.hpp"
#include "render/render_error.hpp"
#include "render/renderer.hpp"
#include "render/transforms.hpp"
#include "render_test_scenes.hpp"

using namespace myofem::render;
using namespace myofem::render::test;

namespace {

constexpr int width = 320;
constexpr int height = 240;

// one renderer for the suite: creating a context and compiling the shaders
// costs a few hundred milliseconds
class RendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer = std::make_unique<Renderer>(width, height, shader_dir); }
  static void TearDownTestSuite() { renderer.reset(); }

  static Eigen::Vector2d project(const Frame& frame, const Eigen::Vector3d& point) {
    return project_to_pixel(frame.camera, width, height, point);
  }

  static std::unique_ptr<Renderer> renderer;
};

std::unique_ptr<Renderer> RendererTest::renderer;

bool red_dominant(const std::uint8_t* rgb) { return rgb[0] > 90 && rgb[0] > 2.5 * rgb[1] && rgb[0] > 2.5 * rgb[2]; }

bool green_dominant(const std::uint8_t* rgb) { return rgb[1] > 60 && rgb[1] > 2 * rgb[0] && rgb[1] > 2 * rgb[2]; }

}  // namespace

TEST(OsMesaContext, IsCoreProfileOnLlvmpipe) {
  const OsMesaContext context;
  EXPECT_TRUE(context.is_current());
  const int version = 10 * context.major_version() + context.minor_version();
  EXPECT_TRUE(version >= 45 || version == 33) << context.version();
  EXPECT_TRUE(context.is_core_profile()) << context.version();
  EXPECT_NE(context.renderer().find("llvmpipe"), std::string::npos) << context.renderer();
}

TEST(OsMesaContext, MovesOwnership) {
  OsMesaContext first;
  OsMesaContext second(std::move(first));
  EXPECT_TRUE(second.is_current());
  EXPECT_THROW(first.make_current(), RenderError);  // NOLINT(bugprone-use-after-move): moved-from is empty
}

TEST_F(RendererTest, CubeIsRedWhereItProjects) {
  const Frame frame = cube_frame();
  const RgbImage image = renderer->render(frame);
  ASSERT_TRUE(image.is_valid());
  EXPECT_EQ(image.width, width);
  EXPECT_EQ(image.height, height);
  // the top face (lit head-on), the front face (y = -1, lit) and the side face x = +1 (in shade)
  for (const Eigen::Vector3d& face_centre : {Eigen::Vector3d(0.0, 0.0, 2.0), Eigen::Vector3d(0.0, -1.0, 1.0)}) {
    const std::uint8_t* rgb = pixel_at(image, project(frame, face_centre));
    EXPECT_TRUE(red_dominant(rgb)) << int(rgb[0]) << " " << int(rgb[1]) << " " << int(rgb[2]);
  }
  const std::uint8_t* shaded = pixel_at(image, project(frame, {1.0, 0.0, 1.0}));
  EXPECT_GT(shaded[0], 2 * shaded[1]);
  EXPECT_LT(brightness(shaded), brightness(pixel_at(image, project(frame, {0.0, 0.0, 2.0}))));
}

TEST_F(RendererTest, BackgroundShowsAwayFromTheScene) {
  const Frame frame = cube_frame();
  const RgbImage image = renderer->render(frame);
  // the image corners see the ground far beyond its fade, or the sky
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{width - 1, 0}, std::pair{0, 5}, std::pair{width - 1, 5}}) {
    const std::uint8_t* rgb = image.at(x, y);
    for (int channel = 0; channel < 3; ++channel) {
      EXPECT_NEAR(rgb[channel], 255.0 * frame.background[channel], 1.0) << "pixel " << x << "," << y;
    }
  }
}

TEST_F(RendererTest, ShadowDarkensTheGround) {
  const Frame frame = cube_frame();
  const RgbImage image = renderer->render(frame);
  // the shadow of the top face's centre, and a ground point as far from the cube out of the shadow
  const Eigen::Vector3d top_centre(0.0, 0.0, 2.0);
  const Eigen::Vector3d in_shadow = top_centre + 2.0 * cube_light_direction;  // z = 0
  const Eigen::Vector3d in_light(1.0, -2.5, 0.0);
  ASSERT_NEAR(in_shadow.z(), 0.0, 1e-12);
  const int shadow_brightness = brightness(pixel_at(image, project(frame, in_shadow)));
  const int light_brightness = brightness(pixel_at(image, project(frame, in_light)));
  EXPECT_LT(shadow_brightness, 0.7 * light_brightness);
  // ground colour: grey, not red
  const std::uint8_t* ground = pixel_at(image, project(frame, in_light));
  EXPECT_LT(std::abs(ground[0] - ground[1]), 20);

  // the key light need not come first: a weak unshadowed light before it changes nothing here
  Frame fill_first = frame;
  Light fill;
  fill.direction = {-1.0, 0.0, -1.0};
  fill.intensity = 0.2;
  fill.casts_shadow = false;
  fill_first.lights.insert(fill_first.lights.begin(), fill);
  const RgbImage fill_image = renderer->render(fill_first);
  EXPECT_LT(brightness(pixel_at(fill_image, project(frame, in_shadow))),
            0.7 * brightness(pixel_at(fill_image, project(frame, in_light))));

  // without the shadow the same point is as bright as the lit one
  Frame unshadowed = frame;
  unshadowed.lights[0].casts_shadow = false;
  const RgbImage lit_image = renderer->render(unshadowed);
  EXPECT_NEAR(brightness(pixel_at(lit_image, project(frame, in_shadow))), light_brightness, 6);
}

TEST_F(RendererTest, ArrowShowsWhereItProjects) {
  Frame frame = cube_frame();
  const Eigen::Vector3d shaft_middle(-2.5, -2.5, 1.2);
  const RgbImage without = renderer->render(frame);
  EXPECT_FALSE(green_dominant(pixel_at(without, project(frame, shaft_middle))));

  frame.arrows.push_back({Eigen::Vector3f(-2.5f, -2.5f, 0.2f), Eigen::Vector3f(0.0f, 0.0f, 2.5f)});
  frame.arrow_radius = 0.2f;
  frame.arrow_color = {0.1f, 0.8f, 0.1f};
  const RgbImage with = renderer->render(frame);
  const std::uint8_t* rgb = pixel_at(with, project(frame, shaft_middle));
  EXPECT_TRUE(green_dominant(rgb)) << int(rgb[0]) << " " << int(rgb[1]) << " " << int(rgb[2]);
  // the head, near the tip
  EXPECT_TRUE(green_dominant(pixel_at(with, project(frame, {-2.5, -2.5, 2.5}))));
  // and nothing beside it
  EXPECT_FALSE(green_dominant(pixel_at(with, project(frame, {-2.5, -4.0, 1.2}))));
}

TEST_F(RendererTest, WireframeLinesShow) {
  Frame frame = cube_frame();
  frame.wireframe_color = {0.0f, 0.0f, 1.0f};
  // a vertical segment beside the cube, and one on its front face
  frame.wireframe_lines.push_back({Eigen::Vector3f(-3.0f, -1.0f, 0.0f), Eigen::Vector3f(-3.0f, -1.0f, 2.0f)});
  frame.wireframe_lines.push_back({Eigen::Vector3f(0.0f, -1.0f, 0.0f), Eigen::Vector3f(0.0f, -1.0f, 2.0f)});
  const RgbImage image = renderer->render(frame);
  // along each segment some pixel near its projection is blue
  for (const Eigen::Vector3d& point : {Eigen::Vector3d(-3.0, -1.0, 1.0), Eigen::Vector3d(0.0, -1.0, 1.0)}) {
    const Eigen::Vector2d where = project(frame, point);
    int bluest = 0;
    for (int dx = -1; dx <= 1; ++dx) {
      const std::uint8_t* rgb = pixel_at(image, where + Eigen::Vector2d(dx, 0.0));
      bluest = std::max(bluest, rgb[2] - std::max(rgb[0], rgb[1]));
    }
    EXPECT_GT(bluest, 40) << "at " << point.transpose();
  }
}

TEST_F(RendererTest, GroundHidesWhatIsBelowIt) {
  Frame frame = cube_frame();
  frame.ground_height = 0.5f;
  const RgbImage image = renderer->render(frame);
  // the front face below z = 0.5 is under the ground; above it, it shows
  EXPECT_FALSE(red_dominant(pixel_at(image, project(frame, {0.0, -1.0, 0.2}))));
  EXPECT_TRUE(red_dominant(pixel_at(image, project(frame, {0.0, -1.0, 1.2}))));
}

TEST_F(RendererTest, SameFrameGivesSameBytes) {
  Frame frame = cube_frame();
  frame.arrows.push_back({Eigen::Vector3f(-2.5f, -2.5f, 0.2f), Eigen::Vector3f(0.3f, 0.2f, 2.5f)});
  frame.arrow_radius = 0.1f;
  frame.wireframe_lines.push_back({Eigen::Vector3f(-1.0f, -1.0f, 0.0f), Eigen::Vector3f(1.0f, -1.0f, 2.0f)});
  const RgbImage first = renderer->render(frame);
  const RgbImage second = renderer->render(frame);
  EXPECT_EQ(first.pixels, second.pixels);

  // another frame in between leaves no trace
  Frame other = cube_frame();
  other.camera.eye = {-5.0, -9.0, 3.0};
  other.ground = false;
  other.meshes[0].color = {0.1f, 0.2f, 0.9f};
  const RgbImage between = renderer->render(other);
  EXPECT_NE(between.pixels, first.pixels);
  RgbImage third;
  renderer->render(frame, third);
  EXPECT_EQ(first.pixels, third.pixels);
}

TEST_F(RendererTest, RejectsMalformedFrames) {
  Frame bad_index = cube_frame();
  bad_index.meshes[0].triangles.back() = 24;  // one past the last vertex
  EXPECT_THROW(renderer->render(bad_index), std::invalid_argument);

  Frame bad_normals = cube_frame();
  bad_normals.meshes[0].normals.pop_back();
  EXPECT_THROW(renderer->render(bad_normals), std::invalid_argument);

  Frame too_many_lights = cube_frame();
  too_many_lights.lights.assign(Renderer::max_lights + 1, Light{});
  EXPECT_THROW(renderer->render(too_many_lights), std::invalid_argument);

  Frame bad_camera = cube_frame();
  bad_camera.camera.target = bad_camera.camera.eye;
  EXPECT_THROW(renderer->render(bad_camera), std::invalid_argument);

  // and the renderer still works afterwards
  EXPECT_TRUE(renderer->render(cube_frame()).is_valid());
}

TEST_F(RendererTest, DrawsWithoutLightsOrGeometry) {
  Frame empty;
  empty.lights.clear();
  empty.ground = false;
  const RgbImage image = renderer->render(empty);
  for (int channel = 0; channel < 3; ++channel) {
    EXPECT_NEAR(image.at(width / 2, height / 2)[channel], 255.0 * empty.background[channel], 1.0);
  }
  // only the ambient term: dim, but still red
  Frame unlit = cube_frame();
  unlit.lights.clear();
  const RgbImage unlit_image = renderer->render(unlit);
  const std::uint8_t* rgb = pixel_at(unlit_image, project(unlit, {0.0, 0.0, 2.0}));
  EXPECT_GT(rgb[0], 2 * rgb[1]);
  EXPECT_LT(rgb[0], 200);
}

TEST(Renderer, DrawsWithoutMultisampling) {
  Renderer single(width, height, shader_dir, 1);
  EXPECT_EQ(single.msaa_samples(), 1);
  const Frame frame = cube_frame();
  const RgbImage image = single.render(frame);
  EXPECT_TRUE(red_dominant(pixel_at(image, project_to_pixel(frame.camera, width, height, {0.0, 0.0, 2.0}))));
  EXPECT_EQ(single.render(frame).pixels, image.pixels);
}

TEST(Renderer, RejectsBadSizes) {
  EXPECT_THROW(Renderer(0, height, shader_dir), std::invalid_argument);
  EXPECT_THROW(Renderer(width, -1, shader_dir), std::invalid_argument);
  EXPECT_THROW(Renderer(width, height, shader_dir, 64), std::invalid_argument);
}

TEST(Renderer, MissingShaderFileIsNamed) {
  const ScratchDirectory empty("no_shaders");
  try {
    Renderer renderer(width, height, empty.path().string());
    FAIL() << "no exception";
  } catch (const ShaderError& error) {
    EXPECT_NE(std::string(error.what()).find(".vert"), std::string::npos) << error.what();
    EXPECT_EQ(error.file().rfind(empty.path().string(), 0), 0u) << error.file();
  }
}

TEST(Renderer, ShaderCompileErrorNamesTheFile) {
  const ScratchDirectory copy("bad_shaders");
  for (const auto& entry : std::filesystem::directory_iterator(shader_dir)) {
    std::filesystem::copy_file(entry.path(), copy.path() / entry.path().filename());
  }
  const std::filesystem::path broken = copy.path() / "surface.frag";
  std::ofstream(broken, std::ios::app) << "\nthis is not GLSL;\n";
  try {
    Renderer renderer(width, height, copy.path().string());
    FAIL() << "no exception";
  } catch (const ShaderError& error) {
    EXPECT_EQ(error.file(), broken.string());
    EXPECT_NE(std::string(error.what()).find(broken.string()), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("compile failed"), std::string::npos) << error.what();
  }
}
