// PNG output (render/png_writer.hpp): a written file reads back, with libpng,
// to the same pixels for every filter; the encoding is deterministic; a file
// that cannot be written throws InputError naming it and leaves nothing
// behind; malformed images are rejected.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/png_writer.hpp"
#include "render_test_scenes.hpp"
#include "util/errors.hpp"

using namespace myofem::render;
using namespace myofem::render::test;

namespace {

class PngFilterTest : public ::testing::TestWithParam<PngFilter> {};

std::string filter_name(const ::testing::TestParamInfo<PngFilter>& info) {
  const char* names[] = {"none", "sub", "up", "paeth", "all"};
  return names[static_cast<int>(info.param)];
}

}  // namespace

TEST_P(PngFilterTest, ReadsBackToTheSamePixels) {
  const ScratchDirectory directory("png_filter_" + std::to_string(static_cast<int>(GetParam())));
  const RgbImage image = pattern_image(97, 45, 3);  // odd sizes: no row padding anywhere
  const std::string path = (directory.path() / "frame.png").string();
  write_png(image, path, {2, GetParam()});
  const RgbImage back = read_png(path);
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_EQ(back.pixels, image.pixels);
}

INSTANTIATE_TEST_SUITE_P(AllFilters, PngFilterTest,
                         ::testing::Values(PngFilter::none, PngFilter::sub, PngFilter::up, PngFilter::paeth,
                                           PngFilter::all),
                         filter_name);

TEST(PngWriter, SamePixelsGiveSameBytes) {
  const ScratchDirectory directory("png_bytes");
  const RgbImage image = pattern_image(64, 32, 1);
  const std::vector<std::uint8_t> first = encode_png(image);
  EXPECT_EQ(encode_png(image), first);
  const std::string path = (directory.path() / "frame.png").string();
  write_png(image, path);
  std::ifstream in(path, std::ios::binary);
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(file, first);
  // no temporary file is left beside it
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(directory.path()), {}), 1);
}

TEST(PngWriter, UnwritablePathThrowsAndLeavesNoFile) {
  const ScratchDirectory directory("png_missing_dir");
  const std::filesystem::path missing = directory.path() / "no_such_directory";
  const std::string path = (missing / "frame.png").string();
  try {
    write_png(pattern_image(8, 8, 0), path);
    FAIL() << "no exception";
  } catch (const myofem::InputError& error) {
    EXPECT_EQ(error.where().file, path);
  }
  EXPECT_FALSE(std::filesystem::exists(missing));
  EXPECT_TRUE(std::filesystem::is_empty(directory.path()));
}

TEST(PngWriter, RejectsMalformedImages) {
  RgbImage short_of_pixels = pattern_image(8, 8, 0);
  short_of_pixels.pixels.pop_back();
  EXPECT_THROW(encode_png(short_of_pixels), std::invalid_argument);
  EXPECT_THROW(encode_png(RgbImage{}), std::invalid_argument);
  EXPECT_THROW(encode_png(pattern_image(8, 8, 0), {10, PngFilter::none}), std::invalid_argument);
}
