// `myofem simulate --cache` and `render --from-cache` through the real
// command: frames drawn from the cache in three ranges are byte-identical to
// one full render that simulates; caches of another scene, of an edited mesh
// or frame rate, truncated or with one flipped byte are refused with exit 2.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "run_command.hpp"

namespace fs = std::filesystem;
using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

const std::string source_scene = std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_sag.toml";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

/// frog_sag shortened to 0.9 s at 100 fps (91 frames), activated at 0.3 s so
/// the fibers pull within the clip; `edit` changes it further.
fs::path short_scene(const fs::path& dir, const std::string& name,
                     const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string text = read_text(source_scene);
  auto replace = [&](const std::string& pattern, const std::string& with) {
    const std::string before = text;
    text = std::regex_replace(text, std::regex(pattern), with);
    EXPECT_NE(text, before) << "frog_sag.toml has no " << pattern;
  };
  replace("\"\\.\\./assets/", "\"" + std::string(MYOFEM_SOURCE_DIR) + "/assets/");
  replace("\nduration = 3\\.0", "\nduration = 0.9");
  replace("\nfps = 30\\.0", "\nfps = 100.0");
  replace("activation = \\[\\[0\\.0, 0\\.0\\], \\[1\\.5, 0\\.0\\], \\[1\\.55, 1\\.0\\]\\]",
          "activation = [[0.0, 0.0], [0.3, 0.0], [0.35, 1.0]]");
  for (const auto& [pattern, with] : edits) replace(pattern, with);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

std::string frame_path(const fs::path& dir, int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", frame);
  return (dir / name).string();
}

void expect_refused(const fs::path& scene, const fs::path& cache, const std::string& why, const fs::path& out) {
  const auto r = run_myofem("render " + quoted(scene) + " --from-cache " + quoted(cache) + " --size 32x18 -o " + quoted(out),
                            ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 2) << why << ": " << r.err;
  EXPECT_EQ(r.err.rfind("error: " + cache.string() + ": ", 0), 0u) << why << ": " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << why << ": " << r.err;
  EXPECT_FALSE(fs::exists(frame_path(out, 0))) << why << ": rendered from a refused cache";
}

}  // namespace

TEST(TrajectoryCache, RangesFromTheCacheAreByteIdenticalToOneFullRender) {
  const fs::path dir = fresh_dir("cache_ranges");
  const fs::path scene = short_scene(dir, "short.toml"), cache = dir / "clip.cache";
  const auto sim = run_myofem("simulate " + quoted(scene) + " --cache " + quoted(cache), ::testing::TempDir());
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  ASSERT_TRUE(fs::exists(cache));

  const fs::path full = dir / "full", parts = dir / "parts";
  const auto r = run_myofem("render " + quoted(scene) + " --size 64x36 -o " + quoted(full), ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string range : {"0:40", "40:80", "80:91"}) {
    const auto p = run_myofem("render " + quoted(scene) + " --from-cache " + quoted(cache) + " --frames " + range +
                                  " --size 64x36 -o " + quoted(parts),
                              ::testing::TempDir());
    ASSERT_EQ(p.exit_code, 0) << range << ": " << p.err;
    EXPECT_EQ(p.err.find("cvode"), std::string::npos) << p.err;
  }
  int compared = 0;
  for (int f = 0; f < 91; ++f) {
    ASSERT_TRUE(fs::exists(frame_path(full, f))) << f;
    ASSERT_TRUE(fs::exists(frame_path(parts, f))) << f;
    EXPECT_EQ(read_text(frame_path(full, f)), read_text(frame_path(parts, f))) << "frame " << f;
    ++compared;
  }
  EXPECT_FALSE(fs::exists(frame_path(full, 91)));
  EXPECT_FALSE(fs::exists(frame_path(parts, 91)));
  EXPECT_EQ(compared, 91);
  // the clip moves: a cache of a frozen state would pass the comparison too
  EXPECT_NE(read_text(frame_path(full, 0)), read_text(frame_path(full, 90)));
}

TEST(TrajectoryCache, ACacheOfAnotherSceneOrDamagedIsRefused) {
  const fs::path dir = fresh_dir("cache_refused");
  const fs::path scene = short_scene(dir, "short.toml"), cache = dir / "clip.cache";
  ASSERT_EQ(run_myofem("simulate " + quoted(scene) + " --cache " + quoted(cache), ::testing::TempDir()).exit_code, 0);
  const fs::path out = dir / "out";

  // scenes the cache was not made from
  expect_refused(short_scene(dir, "longer_mesh.toml", {{"size = \\[1\\.0, 1\\.0, 6\\.0\\]", "size = [1.0, 1.0, 6.2]"}}),
                 cache, "edited mesh", out);
  expect_refused(short_scene(dir, "finer_mesh.toml", {{"divisions = \\[1, 1, 4\\]", "divisions = [1, 1, 5]"}}), cache,
                 "more nodes", out);
  expect_refused(short_scene(dir, "softer.toml", {{"youngs_modulus = 1000\\.0", "youngs_modulus = 900.0"}}), cache,
                 "material", out);
  expect_refused(short_scene(dir, "no_fv.toml", {{"force_velocity = true", "force_velocity = false"}}), cache,
                 "muscle", out);
  expect_refused(short_scene(dir, "fps.toml", {{"\nfps = 100\\.0", "\nfps = 50.0"}}), cache, "frame times", out);
  expect_refused(source_scene, cache, "the full frog_sag scene", out);

  // the cache itself damaged
  const std::string bytes = read_text(cache.string());
  ASSERT_GT(bytes.size(), 1000u);
  auto damaged = [&](const std::string& name, const std::string& content) {
    const fs::path path = dir / name;
    std::ofstream(path, std::ios::binary) << content;
    return path;
  };
  expect_refused(scene, damaged("truncated.cache", bytes.substr(0, bytes.size() - 8)), "truncated", out);
  expect_refused(scene, damaged("header_only.cache", bytes.substr(0, 60)), "cut inside the header", out);
  expect_refused(scene, damaged("empty.cache", ""), "empty", out);
  for (const std::size_t at : {std::size_t{40}, std::size_t{100}, bytes.size() / 2, bytes.size() - 1}) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x01);
    expect_refused(scene, damaged("flipped_" + std::to_string(at) + ".cache", flipped),
                   "bit flipped at byte " + std::to_string(at), out);
  }
  std::string version = bytes;
  version[8] = 2;
  expect_refused(scene, damaged("version.cache", version), "another format version", out);

  // the cache itself still renders
  const auto ok = run_myofem("render " + quoted(scene) + " --from-cache " + quoted(cache) + " --frames 0:1 --size 32x18 -o " +
                                 quoted(out),
                             ::testing::TempDir());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(TrajectoryCache, SimulateNeedsCsvOrCache) {
  const fs::path dir = fresh_dir("cache_cli");
  const fs::path scene = short_scene(dir, "short.toml");
  const auto r = run_myofem("simulate " + quoted(scene), ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  const auto missing = run_myofem("render " + quoted(scene) + " --from-cache " + quoted(dir / "absent.cache") + " -o " +
                                      quoted(dir / "out"),
                                  ::testing::TempDir());
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find("absent.cache"), std::string::npos) << missing.err;
}
