// The bad-input classes beyond malformed files, through the real command:
// a scene asking for more memory than the machine allows, frames beyond GL's
// limits, inputs that are devices or pipes, a trajectory cache cut short
// while render reads it, and every kind of output sent to a full device.
// Each must end with exit 2 (1 where a computation fails) and one clear
// `error:` line, never a crash or a hang.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "run_command.hpp"
#include "short_clip.hpp"

namespace fs = std::filesystem;
using myofem::testing::read_text;
using myofem::testing::last_line;
using myofem::testing::run_myofem;
using myofem::testing::ScratchDir;
using myofem::testing::short_scene;

namespace {

/// A path in single quotes for the shell.
std::string q(const fs::path& path) { return myofem::testing::quoted(path); }

/// Exit 2 with `error: <where>: ...<what>...` as the last line of stderr.
void expect_refused(const myofem::testing::CommandResult& r, const std::string& where, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string line = last_line(r.err);
  EXPECT_EQ(line.rfind("error: " + where, 0), 0u) << line;
  EXPECT_NE(line.find(what), std::string::npos) << line;
}

std::string write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

const char* const small_block =
    "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 1.0]\ndivisions = [1, 1, 1]\n"
    "[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.3\ndensity = 1.0\n"
    "[[fixed]]\nnset = \"ZMIN\"\n";

}  // namespace

TEST(BadInputs, AModelLargerThanTheMachineAllowsIsRefusedBeforeItIsBuilt) {
  // ASan's shadow memory needs an unlimited address space: ulimit -v stops it at start-up
  if (std::getenv("ASAN_OPTIONS")) GTEST_SKIP() << "not under AddressSanitizer";
  const ScratchDir dir("bad_inputs_memory");
  // 20,000 bricks, 87,381 nodes: about 2 GB for shapes, matrices and factor, against 1 GB allowed
  const std::string scene = write(dir.path() / "large.toml",
                                  "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 1.0]\ndivisions = [20, 20, 50]\n"
                                  "[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.3\n"
                                  "density = 1.0\n[[fixed]]\nnset = \"ZMIN\"\n");
  const auto r = run_myofem("static " + q(scene), dir.path().string(), "ulimit -v 1000000;");
  expect_refused(r, scene, "the model needs at least 2.1 GB");
  EXPECT_NE(r.err.find("this machine allows 1.0 GB"), std::string::npos) << r.err;
  // info builds no matrices: it still describes the scene
  EXPECT_EQ(run_myofem("info " + q(scene), dir.path().string(), "ulimit -v 1000000;").exit_code, 0);
}

TEST(BadInputs, FramesBeyondGlsLimitsAreRefused) {
  const ScratchDir dir("bad_inputs_frame_size");
  const std::string scene = write(dir.path() / "block.toml", small_block);
  expect_refused(run_myofem("render " + q(scene) + " --size 100000x100000 -o " + q(dir.path() / "f"),
                            dir.path().string()),
                 "--size", "width and height must lie in 2..8192");
  const std::string wide = write(dir.path() / "wide.toml", std::string(small_block) + "[render]\nwidth = 65536\n");
  expect_refused(run_myofem("render " + q(wide) + " -o " + q(dir.path() / "f"), dir.path().string()), wide,
                 "width: must lie in 2..8192");
  EXPECT_FALSE(fs::exists(dir.path() / "f" / "frame_0000.png"));
}

TEST(BadInputs, DevicesAndPipesAsInputsAreRefusedNotReadForever) {
  const ScratchDir dir("bad_inputs_devices");
  // a mesh deck that is a device
  const std::string zero_mesh = write(dir.path() / "zero_mesh.toml",
                                      "[mesh]\nfile = \"/dev/zero\"\n[material]\nmodel = \"linear\"\n"
                                      "youngs_modulus = 1000.0\npoisson_ratio = 0.3\ndensity = 1.0\n");
  expect_refused(run_myofem("info " + q(zero_mesh), dir.path().string(), "timeout 20"), "/dev/zero",
                 "is a device, a pipe or a socket, not a file");
  // a scene that is a FIFO nobody writes to
  const fs::path fifo = dir.path() / "scene.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(run_myofem("info " + q(fifo), dir.path().string(), "timeout 20"), fifo.string(),
                 "is a device, a pipe or a socket, not a file");
  // a surface that is a device
  const std::string zero_surface = write(dir.path() / "zero_surface.toml",
                                         std::string(small_block) + "[[surface]]\nfile = \"/dev/urandom\"\n");
  const auto surface = run_myofem("render " + q(zero_surface) + " --frames 0:1 --size 16x16 -o " +
                                      q(dir.path() / "f"),
                                  dir.path().string(), "timeout 20");
  EXPECT_EQ(surface.exit_code, 2) << surface.err;
  EXPECT_NE(last_line(surface.err).find("is a device, a pipe or a socket, not a file"), std::string::npos)
      << surface.err;
  // a trajectory cache that is a device: its header says it is none
  const std::string block = write(dir.path() / "block.toml", small_block);
  expect_refused(run_myofem("render " + q(block) + " --from-cache /dev/zero -o " + q(dir.path() / "f"),
                            dir.path().string(), "timeout 20"),
                 "/dev/zero", "not a myofem trajectory cache");
}

TEST(BadInputs, ACacheCutShortWhileRenderReadsItIsRefused) {
  const ScratchDir dir("bad_inputs_truncated_cache");
  const fs::path scene = short_scene(dir, "clip.toml");
  const fs::path cache = dir.path() / "clip.cache";
  ASSERT_EQ(run_myofem("simulate " + q(scene) + " --cache " + q(cache), dir.path().string()).exit_code, 0);
  const std::string whole = read_text(cache.string());
  ASSERT_GT(whole.size(), 100000u);

  // through a pipe that ends early: the reader takes as many bytes as the header says
  const fs::path pipe = dir.path() / "pipe.cache";
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  std::thread writer([&] {
    std::ofstream(pipe, std::ios::binary).write(whole.data(), static_cast<std::streamsize>(whole.size() / 2));
  });
  const auto piped = run_myofem("render " + q(scene) + " --from-cache " + q(pipe) +
                                    " --frames 0:2 --size 32x18 -o " + q(dir.path() / "piped"),
                                dir.path().string(), "timeout 60");
  writer.join();
  expect_refused(piped, pipe.string(), "truncated or damaged trajectory cache: " + std::to_string(whole.size() / 2) +
                                           " bytes, its header says " + std::to_string(whole.size()));
  EXPECT_FALSE(fs::exists(dir.path() / "piped" / "frame_0000.png"));

  // cut and restored over and over while renders read it: each reads it whole or refuses it
  const fs::path racing = dir.path() / "racing.cache";
  fs::copy_file(cache, racing);
  bool stop = false;
  std::thread cutter([&] {
    for (int k = 0; !stop; ++k) {
      ::truncate(racing.c_str(), static_cast<off_t>((k * 7919) % whole.size()));
      std::ofstream(racing, std::ios::binary | std::ios::trunc).write(whole.data(), static_cast<std::streamsize>(whole.size()));
    }
  });
  int refused = 0, drawn = 0;
  for (int run = 0; run < 6; ++run) {
    const auto r = run_myofem("render " + q(scene) + " --from-cache " + q(racing) +
                                  " --frames 0:1 --size 32x18 -o " + q(dir.path() / ("race" + std::to_string(run))),
                              dir.path().string(), "timeout 60");
    if (r.exit_code == 0) {
      ++drawn;
    } else {
      ++refused;
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_EQ(last_line(r.err).rfind("error: " + racing.string() + ":", 0), 0u) << r.err;
    }
  }
  stop = true;
  cutter.join();
  std::printf("racing cache: %d renders drew, %d refused it\n", drawn, refused);
}

TEST(BadInputs, EveryOutputToAFullDeviceExitsTwo) {
  const ScratchDir dir("bad_inputs_full_device");
  const fs::path scene = short_scene(dir, "clip.toml");
  const fs::path cache = dir.path() / "clip.cache";
  ASSERT_EQ(run_myofem("simulate " + q(scene) + " --cache " + q(cache), dir.path().string()).exit_code, 0);
  // each output is a link to /dev/full in a folder of its own: written into, never replaced
  int k = 0;
  auto full = [&](const std::string& name) {
    const fs::path folder = dir.path() / ("out" + std::to_string(++k));
    fs::create_directories(folder);
    const fs::path link = folder / name;
    fs::create_symlink("/dev/full", link);
    return link;
  };
  const std::string s = q(scene), c = q(cache);
  const std::string tension = std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_tension_length.toml";
  struct Case {
    std::string args;  // with {} for the output
    std::string name;
  };
  const std::vector<Case> cases = {
      {"static " + s + " --csv {}", "u.csv"},
      {"modes " + s + " --count 3 --csv {}", "modes.csv"},
      {"simulate " + s + " --csv {}", "rows.csv"},
      {"simulate " + s + " --csv " + q(dir.path() / "rows.csv") + " --displacements {}", "u.csv"},
      {"simulate " + s + " --cache {}", "clip.cache"},
      {"experiment tension-length " + q(tension) + " --csv {}", "tl.csv"},
      {"experiment tension-length " + q(tension) + " --csv " + q(dir.path() / "tl.csv") + " --plot {}",
       "tl.png"},
      {"export " + s + " --from-cache " + c + " --obj {}", "clip.obj"},
      {"export " + s + " --from-cache " + c + " --pc2 {}", "clip.pc2"},
      {"export " + s + " --from-cache " + c + " --mdd {}", "clip.mdd"},
      {"render " + s + " --from-cache " + c + " --frames 0:2 --size 32x18 -o " + q(dir.path() / "movie_frames") +
           " --movie {}",
       "clip.mp4"},
  };
  const bool have_ffmpeg = std::system("command -v ffmpeg >/dev/null 2>&1") == 0;
  for (const auto& test : cases) {
    if (test.name == "clip.mp4" && !have_ffmpeg) continue;  // without ffmpeg --movie only warns
    const fs::path out = full(test.name);
    std::string args = test.args;
    args.replace(args.find("{}"), 2, q(out));
    const auto r = run_myofem(args, dir.path().string(), "timeout 120");
    expect_refused(r, out.string(), "write failed");
    EXPECT_TRUE(fs::is_symlink(out)) << "the device's link was replaced: " << args;
  }
  // frames: frame 1 of a render (from the cache, and simulating) and a .vtu of the series
  for (const std::string& from : {std::string(" --from-cache ") + c, std::string()}) {
    const fs::path frame = full("frame_0001.png");
    const auto r = run_myofem("render " + s + from + " --frames 0:3 --size 32x18 -o " + q(frame.parent_path()),
                              dir.path().string(), "timeout 120");
    expect_refused(r, frame.string(), "write failed");
    EXPECT_TRUE(fs::exists(frame.parent_path() / "frame_0000.png")) << "the frame before it is kept";
  }
  const fs::path vtu = full("clip_0001.vtu");
  expect_refused(run_myofem("export " + s + " --from-cache " + c + " --vtu " + q(vtu.parent_path()),
                            dir.path().string(), "timeout 120"),
                 vtu.string(), "write failed");
  // standard output: info's JSON and modes' table
  for (const std::string& command : {"info " + s, "modes " + s + " --count 3"}) {
    const fs::path err = dir.path() / "stdout.err";
    const int status = std::system(("'" + std::string(MYOFEM_EXECUTABLE) + "' " + command + " >/dev/full 2>" +
                                    q(err) + " </dev/null")
                                       .c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << command << "\n" << read_text(err.string());
    EXPECT_EQ(last_line(read_text(err.string())), "error: standard output: write failed") << command;
  }
}
