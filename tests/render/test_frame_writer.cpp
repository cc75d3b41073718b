// The asynchronous PNG writer (render/frame_writer.hpp): N frames through a
// short queue are all written, in full, and read back to their pixels; the
// first failure comes back from finish() (and from later submits) as the
// writer's InputError; use after finish is an error; dropping the writer
// without finish() neither hangs nor leaves partial files.

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "render/frame_writer.hpp"
#include "render_test_scenes.hpp"
#include "util/errors.hpp"

using namespace myofem::render;
using namespace myofem::render::test;

namespace {

std::string frame_path(const ScratchDirectory& directory, int frame) {
  return (directory.path() / ("frame_" + std::to_string(frame) + ".png")).string();
}

}  // namespace

TEST(FrameWriter, WritesEveryFrame) {
  const ScratchDirectory directory("writer_all");
  constexpr int num_frames = 7;
  FrameWriter writer(2);
  for (int frame = 0; frame < num_frames; ++frame) writer.submit(pattern_image(40, 30, frame), frame_path(directory, frame));
  writer.finish();
  EXPECT_EQ(writer.num_written(), static_cast<std::size_t>(num_frames));
  for (int frame = 0; frame < num_frames; ++frame) {
    EXPECT_EQ(read_png(frame_path(directory, frame)).pixels, pattern_image(40, 30, frame).pixels) << frame;
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(directory.path()), {}), num_frames);
}

TEST(FrameWriter, FinishRethrowsTheFirstFailure) {
  const ScratchDirectory directory("writer_failure");
  FrameWriter writer(4);
  writer.submit(pattern_image(16, 16, 0), frame_path(directory, 0));
  const std::string bad = (directory.path() / "missing" / "frame_1.png").string();
  writer.submit(pattern_image(16, 16, 1), bad);
  try {
    writer.finish();
    FAIL() << "no exception";
  } catch (const myofem::InputError& error) {
    EXPECT_EQ(error.where().file, bad);
  }
  EXPECT_THROW(writer.finish(), myofem::InputError);
  EXPECT_TRUE(std::filesystem::exists(frame_path(directory, 0)));
  EXPECT_EQ(writer.num_written(), 1u);
}

TEST(FrameWriter, SubmitAfterFinishIsAnError) {
  FrameWriter writer;
  writer.finish();
  EXPECT_THROW(writer.submit(pattern_image(4, 4, 0), "unused.png"), std::logic_error);
}

TEST(FrameWriter, DroppingWithoutFinishLeavesOnlyWholeFiles) {
  const ScratchDirectory directory("writer_drop");
  {
    FrameWriter writer(1);
    for (int frame = 0; frame < 5; ++frame) writer.submit(pattern_image(200, 100, frame), frame_path(directory, frame));
  }
  // every file that is there reads back whole; no temporary file is left
  for (const auto& entry : std::filesystem::directory_iterator(directory.path())) {
    EXPECT_EQ(entry.path().extension(), ".png") << entry.path();
    EXPECT_NO_THROW(read_png(entry.path().string())) << entry.path();
  }
}
