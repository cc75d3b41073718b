// The default framing, measured from pixels: every shipped clip (each scene
// with a [render] table), rendered as a new user would with no [camera], its
// muscle painted a colour nothing else has and the arrows and overlay off,
// shows the muscle across at least 55% of the frame's width or height in
// every frame of the clip (the refined frog, a solver-timing scene: its first
// two frames).

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "png_image.hpp"
#include "run_command.hpp"
#include "short_clip.hpp"

namespace fs = std::filesystem;
using myofem::render::RgbImage;
using myofem::testing::quoted;
using myofem::testing::run_myofem;
using myofem::testing::ScratchDir;

namespace {

constexpr double required_span = 0.55;

/// Paths in the scene made absolute (the copy lives elsewhere).
void absolute_file(toml::table& table, const fs::path& scene_dir, const std::string& key = "file") {
  if (const auto file = table[key].value<std::string>())
    if (!fs::path(*file).is_absolute()) table.insert_or_assign(key, (scene_dir / *file).lexically_normal().string());
}

/// The shipped scene as a new user renders it, its muscle green and nothing in front of it.
fs::path user_view(const fs::path& shipped, const fs::path& dir) {
  toml::table scene = toml::parse_file(shipped.string());
  const fs::path scene_dir = shipped.parent_path();
  scene.erase("camera");
  scene.erase("camera_key");
  auto absolute_mesh = [&](toml::table& mesh) {
    absolute_file(mesh, scene_dir);
    absolute_file(mesh, scene_dir, "surface");  // a cage generated as the scene loads, and its bones
    if (auto* bones = mesh["attach"].as_array())
      for (auto& bone : *bones)
        if (auto* table = bone.as_table()) absolute_file(*table, scene_dir);
  };
  if (auto* mesh = scene["mesh"].as_table()) absolute_mesh(*mesh);
  if (auto* muscles = scene["muscles"].as_array())  // a scene of several: each muscle's own mesh
    for (auto& muscle : *muscles)
      if (auto* mesh = (*muscle.as_table())["mesh"].as_table()) absolute_mesh(*mesh);
  bool any_embedded = false;
  if (auto* surfaces = scene["surface"].as_array())
    for (auto& item : *surfaces) {
      toml::table& surface = *item.as_table();
      absolute_file(surface, scene_dir);
      if (surface["embedded"].value_or(true)) {
        surface.insert_or_assign("color", toml::array{0.1, 0.9, 0.1});
        any_embedded = true;
      }
    }
  if (auto* colliders = scene["collider"].as_array())
    for (auto& item : *colliders) absolute_file(*item.as_table(), scene_dir);
  toml::table& render = *scene["render"].as_table();
  render.insert_or_assign("arrows", false);
  render.insert_or_assign("overlay", false);
  render.insert_or_assign("color_by", "none");
  if (!any_embedded) render.insert_or_assign("mesh_color", toml::array{0.1, 0.9, 0.1});
  // the refined frog (a solver-timing scene, minutes of simulation): its first two frames
  if (shipped.stem() == "frog_sag_refined") scene["simulation"].as_table()->insert_or_assign("duration", 0.034);
  const fs::path copy = dir / shipped.filename();
  std::ofstream(copy) << scene << "\n";
  return copy;
}

/// The share of the width and of the height that the green pixels span.
std::pair<double, double> muscle_span(const RgbImage& image) {
  int x0 = image.width, x1 = -1, y0 = image.height, y1 = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* rgb = image.at(x, y);
      if (rgb[1] > 40 && rgb[1] > 1.4 * rgb[0] && rgb[1] > 1.4 * rgb[2]) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
    }
  if (x1 < 0) return {0.0, 0.0};
  return {(x1 - x0 + 1.0) / image.width, (y1 - y0 + 1.0) / image.height};
}

std::vector<fs::path> shipped_clips() {
  std::vector<fs::path> clips;
  for (const auto& entry : fs::directory_iterator(std::string(MYOFEM_SOURCE_DIR) + "/scenes"))
    if (entry.path().extension() == ".toml" && toml::parse_file(entry.path().string()).contains("render"))
      clips.push_back(entry.path());
  std::sort(clips.begin(), clips.end());
  return clips;
}

}  // namespace

TEST(MovieFraming, EveryShippedClipShowsItsMuscleOverHalfTheFrame) {
  const ScratchDir dir("movie_framing");
  const std::vector<fs::path> clips = shipped_clips();
  ASSERT_GE(clips.size(), 5u) << "the shipped clips are missing";
  for (const fs::path& shipped : clips) {
    const fs::path scene = user_view(shipped, dir);
    const fs::path frames = dir.path() / shipped.stem();
    const auto r = run_myofem("render " + quoted(scene) + " --size 192x108 -o " + quoted(frames), dir.path().string());
    ASSERT_EQ(r.exit_code, 0) << shipped << "\n" << r.err;
    double least = 1.0, least_width = 0.0, least_height = 0.0;
    long least_frame = -1, num_frames = 0;
    for (const auto& entry : fs::directory_iterator(frames)) {
      const RgbImage image = myofem::testing::read_png_image(entry.path().string());
      ASSERT_TRUE(image.is_valid()) << entry.path();
      const auto [width, height] = muscle_span(image);
      ++num_frames;
      if (std::max(width, height) < least) {
        least = std::max(width, height), least_width = width, least_height = height;
        least_frame = std::stol(entry.path().stem().string().substr(6));
      }
    }
    ASSERT_GE(num_frames, 2) << shipped;
    std::printf("%s: %ld frames; the smallest muscle spans %.0f%% of the width, %.0f%% of the height (frame %ld)\n",
                shipped.stem().c_str(), num_frames, 100.0 * least_width, 100.0 * least_height, least_frame);
    EXPECT_GE(least, required_span) << shipped.stem() << " frame " << least_frame;
  }
}
