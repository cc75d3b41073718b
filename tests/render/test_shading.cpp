// The renderer's newer shading, on the cube scene: colours per vertex shade
// as given; the highlight along the fibers follows their direction and is
// off at weight 0; the contact shadow darkens the ground beside the cube's
// foot and nowhere far from it; what lies below the ground is cut away (the
// ground is drawn under everything when the eye is above it); an overlay is
// drawn over the image; the multisampled pass's tiles cover every triangle.

#include <gtest/gtest.h>

#include <memory>

#include "render/coverage_tiles.hpp"
#include "render/renderer.hpp"
#include "render/transforms.hpp"
#include "render_test_scenes.hpp"

using namespace myofem::render;
using namespace myofem::render::test;

namespace {

constexpr int width = 320;
constexpr int height = 240;

class ShadingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { renderer = std::make_unique<Renderer>(width, height, shader_dir); }
  static void TearDownTestSuite() { renderer.reset(); }
  static const std::uint8_t* at(const RgbImage& image, const Frame& frame, const Eigen::Vector3d& point) {
    return pixel_at(image, project_to_pixel(frame.camera, width, height, point));
  }
  static std::unique_ptr<Renderer> renderer;
};
std::unique_ptr<Renderer> ShadingTest::renderer;

long differing_pixels(const RgbImage& a, const RgbImage& b) {
  long count = 0;
  for (std::size_t p = 0; p < a.pixels.size(); p += 3)
    count += a.pixels[p] != b.pixels[p] || a.pixels[p + 1] != b.pixels[p + 1] || a.pixels[p + 2] != b.pixels[p + 2];
  return count;
}

}  // namespace

TEST_F(ShadingTest, ColoursPerVertexShadeAsGiven) {
  Frame frame = cube_frame();
  SurfaceMesh& cube = frame.meshes.front();
  // green where x < 0, blue where x > 0 (each face's own vertices)
  for (const Eigen::Vector3f& p : cube.positions)
    cube.colors.push_back(p.x() < 0.0f ? Eigen::Vector3f(0.05f, 0.9f, 0.05f) : Eigen::Vector3f(0.05f, 0.05f, 0.9f));
  const RgbImage image = renderer->render(frame);
  const std::uint8_t* top_left = at(image, frame, {-0.8, 0.0, 2.0});
  const std::uint8_t* top_right = at(image, frame, {0.8, 0.0, 2.0});
  EXPECT_GT(top_left[1], 2 * top_left[2]) << "green end";
  EXPECT_GT(top_right[2], 2 * top_right[1]) << "blue end";
  Frame wrong = cube_frame();
  wrong.meshes.front().colors.resize(3);
  EXPECT_THROW(renderer->render(wrong), std::invalid_argument);
}

TEST_F(ShadingTest, TheFiberHighlightFollowsTheFibers) {
  Frame plain = cube_frame();
  plain.meshes.front().specular = 0.8f;
  Frame along_x = plain, along_y = plain, weightless = plain;
  along_x.meshes.front().fiber_directions.assign(plain.meshes.front().positions.size(), Eigen::Vector3f::UnitX());
  along_x.meshes.front().fiber_highlight = 1.0f;
  along_y.meshes.front().fiber_directions.assign(plain.meshes.front().positions.size(), Eigen::Vector3f::UnitY());
  along_y.meshes.front().fiber_highlight = 1.0f;
  weightless.meshes.front().fiber_directions = along_x.meshes.front().fiber_directions;
  const RgbImage base = renderer->render(plain);
  EXPECT_EQ(renderer->render(weightless).pixels, base.pixels) << "weight 0 is no highlight";
  const RgbImage x = renderer->render(along_x), y = renderer->render(along_y);
  EXPECT_GT(differing_pixels(x, base), 500);
  EXPECT_GT(differing_pixels(x, y), 500) << "the highlight does not depend on the fibers' direction";
}

TEST_F(ShadingTest, TheContactShadowDarkensTheGroundAtTheFootOnly) {
  Frame frame = cube_frame();
  frame.lights.front().casts_shadow = false;  // no key shadow: only the contact shadow darkens the ground
  const RgbImage open = renderer->render(frame);
  frame.contact_shadow = true;
  const RgbImage grounded = renderer->render(frame);
  const Eigen::Vector3d foot(0.0, -1.04, 0.0), far(3.0, -4.0, 0.0);  // just in front of the cube, and away
  EXPECT_LT(brightness(at(grounded, frame, foot)), 0.85 * brightness(at(open, frame, foot)));
  EXPECT_EQ(brightness(at(grounded, frame, far)), brightness(at(open, frame, far)));
  // lifted far off the ground the cube casts none
  Frame lifted = frame;
  for (Eigen::Vector3f& p : lifted.meshes.front().positions) p.z() += 3.0f;
  lifted.contact_shadow = false;
  const RgbImage lifted_open = renderer->render(lifted);
  lifted.contact_shadow = true;
  EXPECT_EQ(renderer->render(lifted).pixels, lifted_open.pixels);
}

TEST_F(ShadingTest, WhatIsBelowTheGroundIsCutAway) {
  // a green slab sunk half into the ground: its lower half does not show through it
  Frame frame = cube_frame();
  frame.meshes.push_back(make_box({1.5f, -3.0f, -1.0f}, {2.5f, -2.0f, 1.0f}, {0.05f, 0.8f, 0.05f}));
  const RgbImage image = renderer->render(frame);
  const std::uint8_t* above = at(image, frame, {2.0, -3.0, 0.5});   // its front face, above the ground
  EXPECT_GT(above[1], 2 * above[0]);
  const std::uint8_t* ground_in_front = at(image, frame, {2.0, -3.6, 0.0});
  EXPECT_LT(std::abs(ground_in_front[0] - ground_in_front[1]), 20) << "grey ground, not the slab under it";
}

TEST_F(ShadingTest, AnOverlayIsDrawnOverTheImage) {
  Frame frame = cube_frame();
  const RgbImage plain = renderer->render(frame);
  frame.overlay.lines = {"t = 1.000 s"};
  const RgbImage text = renderer->render(frame);
  long changed_top_left = 0, changed_elsewhere = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool differs = plain.at(x, y)[0] != text.at(x, y)[0] || plain.at(x, y)[1] != text.at(x, y)[1];
      (x < width / 3 && y < height / 6 ? changed_top_left : changed_elsewhere) += differs;
    }
  EXPECT_GT(changed_top_left, 100);
  EXPECT_EQ(changed_elsewhere, 0);
}

TEST(CoverageTiles, EveryTriangleIsInsideTheRuns) {
  const Frame frame = cube_frame();
  const Eigen::Matrix4d matrix = view_projection(frame.camera, width, height);
  std::vector<float> vertices;
  for (const Eigen::Vector3f& p : frame.meshes.front().positions) vertices.insert(vertices.end(), {p.x(), p.y(), p.z()});
  const std::vector<std::uint32_t>& indices = frame.meshes.front().triangles;
  CoverageTiles tiles(matrix, width, height);
  tiles.add_triangles(vertices, frame.meshes.front().positions.size(), 3, indices, indices.size());
  const std::vector<PixelRect> runs = tiles.runs();
  ASSERT_FALSE(runs.empty());
  auto covered = [&](double x, double y) {
    for (const PixelRect& r : runs)
      if (x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height) return true;
    return false;
  };
  long area = 0;
  for (const PixelRect& r : runs) area += static_cast<long>(r.width) * r.height;
  EXPECT_LT(area, width * height / 2) << "a cube covers less than half the image";
  for (const Eigen::Vector3f& p : frame.meshes.front().positions) {
    const Eigen::Vector4d clip = matrix * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
    EXPECT_TRUE(covered(0.5 * (clip.x() / clip.w() + 1.0) * width, 0.5 * (clip.y() / clip.w() + 1.0) * height));
  }
  CoverageTiles everything(matrix, width, height);
  everything.cover_everything();
  const PixelRect all = CoverageTiles::bounds(everything.runs());
  EXPECT_EQ(all.width, width);
  EXPECT_EQ(all.height, height);
}
