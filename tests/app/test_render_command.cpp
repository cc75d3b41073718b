// `myofem render` through the real command: six whole PNG frames, byte-
// identical across two runs; a sub-range reproduces the same frames of the
// full range byte for byte; a render killed with SIGKILL midway leaves only
// whole PNGs; bad arguments exit 2. The simulation runs on a thread of its
// own: when it fails mid-clip the frames before the failure are still drawn
// and written whole, with the same error as `simulate`; when a frame cannot
// be written the simulation stops soon after.

#include <gtest/gtest.h>
#include <png.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <thread>

#include "run_command.hpp"
#include "util/shell_quote.hpp"
#include "short_clip.hpp"

namespace fs = std::filesystem;
using myofem::testing::read_text;
using myofem::testing::last_line;
using myofem::testing::run_myofem;
using myofem::testing::quoted;
using myofem::testing::ScratchDir;
using myofem::testing::short_clip_frames;
using myofem::testing::short_scene;

namespace {

const std::string scene = std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_sag.toml";

fs::path fresh_dir(const std::string& name) {
  // the pid keeps concurrent runs from other checkouts apart
  const fs::path dir = fs::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

std::string frame_path(const fs::path& dir, int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", frame);
  return (dir / name).string();
}

/// True when libpng decodes the whole file (a truncated PNG fails).
bool is_whole_png(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return false;
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  const bool ok = png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr) != 0;
  png_image_free(&image);
  return ok;
}

long png_count(const fs::path& dir) {
  long count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) count += entry.path().extension() == ".png" && entry.is_regular_file();
  return count;
}

}  // namespace

TEST(RenderCommand, SixWholeFramesByteIdenticalAcrossRuns) {
  const fs::path a = fresh_dir("render_a"), b = fresh_dir("render_b");
  for (const auto& dir : {a, b}) {
    const auto r = run_myofem("render '" + scene + "' --frames 0:6 --size 320x180 -o '" + dir.string() + "'", ::testing::TempDir());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (int f = 0; f < 6; ++f) {
    ASSERT_TRUE(is_whole_png(frame_path(a, f))) << f;
    EXPECT_EQ(read_text(frame_path(a, f)), read_text(frame_path(b, f))) << "frame " << f << " differs between runs";
  }
  EXPECT_FALSE(fs::exists(frame_path(a, 6)));
}

TEST(RenderCommand, SubRangeReproducesTheFullRender) {
  const fs::path full = fresh_dir("render_full"), part = fresh_dir("render_part");
  ASSERT_EQ(run_myofem("render '" + scene + "' --frames 0:12 --size 160x90 -o '" + full.string() + "'", ::testing::TempDir()).exit_code, 0);
  ASSERT_EQ(run_myofem("render '" + scene + "' --frames 7:10 --size 160x90 -o '" + part.string() + "'", ::testing::TempDir()).exit_code, 0);
  for (int f = 0; f < 12; ++f) EXPECT_EQ(fs::exists(frame_path(part, f)), f >= 7 && f < 10) << f;
  for (int f = 7; f < 10; ++f) EXPECT_EQ(read_text(frame_path(full, f)), read_text(frame_path(part, f))) << "frame " << f;
}

TEST(RenderCommand, KilledMidwayLeavesOnlyWholeFrames) {
  const fs::path dir = fresh_dir("render_killed");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string out = dir.string();
    execl(MYOFEM_EXECUTABLE, MYOFEM_EXECUTABLE, "render", scene.c_str(), "--size", "640x360", "-o", out.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // wait for a few frames, then kill without warning
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && !fs::exists(frame_path(dir, 5)))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the render finished before it could be killed";
  int whole = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".png") continue;
    EXPECT_TRUE(is_whole_png(entry.path().string())) << entry.path() << " is not a whole PNG";
    ++whole;
  }
  EXPECT_GE(whole, 5);
}

TEST(RenderCommand, BadArgumentsExitTwo) {
  const fs::path dir = fresh_dir("render_bad");
  for (const std::string args : {" --frames 5:2", " --frames 0:100000", " --size 12", " --frames x"}) {
    const auto r = run_myofem("render '" + scene + "' -o '" + dir.string() + "'" + args, ::testing::TempDir());
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  }
}

TEST(RenderCommand, MovieThroughFfmpegOrAClearMessage) {
  // a quote, a space and ffmpeg's pattern character in the paths
  const fs::path dir = fresh_dir("render_movie") / "it's 100%";
  fs::create_directories(dir);
  const std::string movie = (dir / "clip 1.mp4").string();
  // an odd size: H.264 needs even ones, so the movie is padded
  const auto r = run_myofem("render '" + scene + "' --frames 0:4 --size 161x91 -o " + myofem::shell_quote(dir.string()) +
                                " --movie " + myofem::shell_quote(movie),
                            ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    EXPECT_NE(r.err.find("ffmpeg is not installed"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(movie));
    GTEST_SKIP() << "ffmpeg is not installed: checked the message only";
  }
  ASSERT_TRUE(fs::exists(movie));
  EXPECT_GT(fs::file_size(movie), 0u);
  if (std::system("command -v ffprobe >/dev/null 2>&1") == 0) {
    const std::string probe = (dir / "probe.txt").string();
    std::system(("ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,pix_fmt,width,height,nb_frames "
                 "-of default=nw=1 " + myofem::shell_quote(movie) + " > " + myofem::shell_quote(probe)).c_str());
    const std::string info = read_text(probe);
    EXPECT_NE(info.find("codec_name=h264"), std::string::npos) << info;
    EXPECT_NE(info.find("pix_fmt=yuv420p"), std::string::npos) << info;
    EXPECT_NE(info.find("width=162"), std::string::npos) << info;
    EXPECT_NE(info.find("height=92"), std::string::npos) << info;
    EXPECT_NE(info.find("nb_frames=4"), std::string::npos) << info;
  }
}

TEST(RenderCommand, SolverFailureMidClipWritesTheFramesBeforeItThenExitsOne) {
  const ScratchDir dir("render_solver_failure");
  // 150 steps between two frames suffice until the activation at 0.3 s, not after it
  // a [camera]: each frame is drawn as soon as it is simulated (see below for the framed clip)
  auto edits = myofem::testing::streaming_edits();
  const fs::path healthy = short_scene(dir, "healthy.toml", edits);
  edits.emplace_back("\natol = 1e-6", "\natol = 1e-6\nmax_num_steps = 150");
  const fs::path failing = short_scene(dir, "failing.toml", edits);
  // the reference: simulate's report of the same failure and its rows, one per frame reached
  const auto simulated = run_myofem("simulate " + quoted(failing) + " --csv " + quoted(dir.path() / "rows.csv"), dir.path().string());
  ASSERT_EQ(simulated.exit_code, 1) << simulated.err;
  std::string header;
  const long reached = static_cast<long>(myofem::testing::read_numeric_csv((dir.path() / "rows.csv").string(), header).size());
  ASSERT_GT(reached, 10);
  ASSERT_LT(reached, short_clip_frames);

  const fs::path out = dir.path() / "frames";
  const auto r = run_myofem("render " + quoted(failing) + " --size 160x90 -o " + quoted(out), dir.path().string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(last_line(r.err), last_line(simulated.err));  // error: ... at t = <time> s: <cause>
  EXPECT_NE(last_line(r.err).find("CV_TOO_MUCH_WORK"), std::string::npos) << r.err;

  // every frame before the failure, whole and the same as a healthy run's, and none after
  const fs::path reference = dir.path() / "reference";
  ASSERT_EQ(run_myofem("render " + quoted(healthy) + " --frames 0:" + std::to_string(reached) + " --size 160x90 -o " +
                           quoted(reference),
                       dir.path().string())
                .exit_code,
            0);
  for (long f = 0; f < reached; ++f) {
    ASSERT_TRUE(is_whole_png(frame_path(out, f))) << "frame " << f << " of " << reached << "\n" << r.err;
    EXPECT_EQ(read_text(frame_path(out, f)), read_text(frame_path(reference, f))) << "frame " << f;
  }
  EXPECT_EQ(png_count(out), reached);

  // framed from the clip (no [camera]), the clip so far is simulated first; its frames are written whole
  const fs::path framed = short_scene(dir, "framed.toml", {{"\natol = 1e-6", "\natol = 1e-6\nmax_num_steps = 150"}});
  const fs::path framed_out = dir.path() / "framed_frames";
  const auto f = run_myofem("render " + quoted(framed) + " --size 160x90 -o " + quoted(framed_out), dir.path().string());
  EXPECT_EQ(f.exit_code, 1) << f.err;
  EXPECT_EQ(last_line(f.err), last_line(simulated.err));
  EXPECT_EQ(png_count(framed_out), reached);
  for (long frame = 0; frame < reached; ++frame) EXPECT_TRUE(is_whole_png(frame_path(framed_out, frame))) << frame;
}

TEST(RenderCommand, UnwritableFrameStopsTheSimulationAndExitsTwo) {
  const ScratchDir dir("render_write_failure");
  const fs::path scene = short_scene(dir, "clip.toml", myofem::testing::streaming_edits());
  const fs::path out = dir.path() / "frames";
  // frame 3's name is taken by a folder that is not empty: its PNG cannot be put in place
  fs::create_directories(fs::path(frame_path(out, 3)) / "taken");
  const auto r = run_myofem("render " + quoted(scene) + " --size 160x90 -o " + quoted(out) + " --profile", dir.path().string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("error: " + frame_path(out, 3) + ": cannot write file"), std::string::npos) << r.err;
  for (int f = 0; f < 3; ++f) EXPECT_TRUE(is_whole_png(frame_path(out, f))) << f;
  // the integration stopped a few frames later (the PNG and sample queues are
  // short), not at the end of the clip's 91
  long samples = -1;
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("profile: solve.sample_state ", 0) == 0) std::istringstream(line.substr(28)) >> samples;
  EXPECT_GT(samples, 3) << r.err;
  EXPECT_LT(samples, short_clip_frames / 3) << r.err;
}
