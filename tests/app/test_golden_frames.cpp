// Golden frames: small renders (320 x 180) of the scenes and frames listed in
// tests/golden/goldens.txt (one line per scene, e.g. frog_sag at rest, frame 0,
// sagging, frame 30, and pulled taut, frame 75), each compared with
// tests/golden/<scene>_NNNN.png.
//
// Metric: per pixel, the largest difference over the R, G, B channels (0-255).
// A frame passes when fewer than 0.5% of its pixels differ by more than 8 and
// the mean difference is below 0.25. On one machine llvmpipe is deterministic
// (the frames match exactly); the margin absorbs rasteriser changes between
// Mesa versions, which move edge pixels (anti-aliasing, shadow-map rounding),
// while a changed colour or light moves every pixel of the muscle or of the
// ground: a 10% change of the muscle's red fails it.
// On failure the actual frame and a diff image are written next to the test
// output (build/tests/golden_failures/). Regenerate the goldens on purpose,
// never automatically, with tools/update_goldens.sh. The README's contact
// sheet of the frog clip is held to the same metric.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "render/png_writer.hpp"
#include "render/rgb_image.hpp"
#include "png_image.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using myofem::render::RgbImage;
using myofem::testing::read_png_image;
using myofem::testing::run_myofem;

namespace {

constexpr int channel_threshold = 8;
constexpr double max_fraction_over = 0.005;
constexpr double max_mean_difference = 0.25;

/// Compares an image with its golden by the metric above; on failure writes
/// the actual image and the diff to build/tests/golden_failures/<prefix>_actual_<suffix>, <prefix>_diff_<suffix>.
void expect_like_golden(const RgbImage& actual, const RgbImage& golden, const std::string& prefix, const std::string& suffix,
                        const std::string& what) {
  ASSERT_EQ(actual.width, golden.width) << what;
  ASSERT_EQ(actual.height, golden.height) << what;
  RgbImage diff = actual;
  long over = 0;
  double total = 0.0;
  const std::size_t num_pixels = static_cast<std::size_t>(actual.width) * actual.height;
  for (std::size_t p = 0; p < num_pixels; ++p) {
    int largest = 0;
    for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(actual.pixels[3 * p + c] - golden.pixels[3 * p + c]));
    total += largest;
    if (largest > channel_threshold) ++over;
    const auto shade = static_cast<std::uint8_t>(std::min(255, 4 * largest));
    diff.pixels[3 * p] = shade;
    diff.pixels[3 * p + 1] = diff.pixels[3 * p + 2] = static_cast<std::uint8_t>(largest > channel_threshold ? 0 : shade);
  }
  const double fraction = static_cast<double>(over) / static_cast<double>(num_pixels);
  const double mean = total / static_cast<double>(num_pixels);
  std::printf("%s: %.4f%% of pixels differ by more than %d, mean difference %.4f\n", what.c_str(), 100 * fraction,
              channel_threshold, mean);
  if (!(fraction < max_fraction_over && mean < max_mean_difference)) {
    const fs::path failures = fs::path(MYOFEM_BINARY_DIR) / "golden_failures";
    fs::create_directories(failures);
    myofem::render::write_png(actual, (failures / (prefix + "_actual_" + suffix)).string());
    myofem::render::write_png(diff, (failures / (prefix + "_diff_" + suffix)).string());
    std::printf("wrote the actual image and the diff to %s\n", failures.c_str());
  }
  EXPECT_LT(fraction, max_fraction_over) << what;
  EXPECT_LT(mean, max_mean_difference) << what;
}

struct GoldenCase {
  std::string scene;
  int frame;
};

/// The cases of tests/golden/goldens.txt: "scene frame frame ..." per line, # comments.
std::vector<GoldenCase> golden_cases() {
  std::vector<GoldenCase> cases;
  std::ifstream in(std::string(MYOFEM_SOURCE_DIR) + "/tests/golden/goldens.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string scene;
    fields >> scene;
    for (int frame; fields >> frame;) cases.push_back({scene, frame});
  }
  return cases;
}

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.scene << " frame " << c.frame; }

std::string case_name(const ::testing::TestParamInfo<GoldenCase>& info) {
  return info.param.scene + "_" + std::to_string(info.param.frame);
}

class GoldenFrames : public ::testing::TestWithParam<GoldenCase> {};

}  // namespace

TEST_P(GoldenFrames, MatchesGolden) {
  const std::string scene = GetParam().scene;
  const int frame = GetParam().frame;
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", frame);
  const fs::path out_dir = fs::path(::testing::TempDir()) / ("golden_" + scene + "_" + std::to_string(frame) + "_" +
                                                             std::to_string(::getpid()));
  fs::remove_all(out_dir);
  const auto r = run_myofem(std::string("render '") + MYOFEM_SOURCE_DIR + "/scenes/" + scene + ".toml' --size 320x180 --frames " +
                                std::to_string(frame) + ":" + std::to_string(frame + 1) + " -o '" + out_dir.string() + "'",
                            ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const std::string golden_path = std::string(MYOFEM_SOURCE_DIR) + "/tests/golden/" + scene + "_" + std::string(name).substr(6);
  const RgbImage actual = read_png_image((out_dir / name).string());
  const RgbImage golden = read_png_image(golden_path);
  ASSERT_TRUE(actual.is_valid()) << "no frame rendered";
  ASSERT_TRUE(golden.is_valid()) << "missing golden " << golden_path << " (tools/update_goldens.sh makes them)";
  expect_like_golden(actual, golden, scene, std::string(name).substr(6), scene + " frame " + std::to_string(frame));
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenFrames, ::testing::ValuesIn(golden_cases()), case_name);

TEST(GoldenList, NamesScenesAndFrames) {
  const auto cases = golden_cases();
  ASSERT_FALSE(cases.empty()) << "tests/golden/goldens.txt lists no frames";
  for (const auto& c : cases) {
    EXPECT_TRUE(fs::exists(std::string(MYOFEM_SOURCE_DIR) + "/scenes/" + c.scene + ".toml")) << c.scene;
    EXPECT_GE(c.frame, 0) << c.scene;
  }
}

// The README's contact sheet of the frog clip is what the tool writes, by
// the command the README gives (tools/update_goldens.sh remakes it with the goldens).
TEST(ReadmeContactSheet, IsWhatRenderWritesForTheFrogClip) {
  const fs::path sheet = fs::path(::testing::TempDir()) / ("readme_sheet_" + std::to_string(::getpid()) + ".png");
  const auto r = run_myofem(std::string("render '") + MYOFEM_SOURCE_DIR + "/scenes/frog_sag.toml' --size 320x180 --contact-sheet '" +
                                sheet.string() + "' --every 15",
                            ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const RgbImage actual = read_png_image(sheet.string());
  const RgbImage readme = read_png_image(std::string(MYOFEM_SOURCE_DIR) + "/assets/doc/frog_sag_contact_sheet.png");
  fs::remove(sheet);
  ASSERT_TRUE(actual.is_valid()) << "no sheet written";
  ASSERT_TRUE(readme.is_valid()) << "the README's contact sheet is missing";
  expect_like_golden(actual, readme, "readme", "frog_sag_contact_sheet.png", "the README's contact sheet");
}
