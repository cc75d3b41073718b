// `myofem simulate --cache` and `render --from-cache` through the real
// command: frames drawn from the cache in three ranges are byte-identical to
// one full render that simulates; caches of another scene, of an edited mesh
// or frame rate, truncated or with one flipped byte are refused with exit 2.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>

#include "run_command.hpp"
#include "short_clip.hpp"
#include "little_endian.hpp"

using myofem::testing::little_endian;

namespace fs = std::filesystem;
using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

using myofem::testing::ScratchDir;
using myofem::testing::quoted;
using myofem::testing::short_scene;
const std::string source_scene = myofem::testing::frog_sag_scene;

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
  const ScratchDir scratch("cache_ranges");
  const fs::path& dir = scratch.path();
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
  const ScratchDir scratch("cache_refused");
  const fs::path& dir = scratch.path();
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
  expect_refused(short_scene(dir, "slack.toml", {{"measure = true", "measure = true\nslack = 0.1"}}), cache,
                 "a tendon's slack", out);
  expect_refused(source_scene, cache, "the full frog_sag scene", out);

  // colliders decide the motion too: a cache made with one sphere fits neither another sphere nor none
  auto with_sphere = [&](const std::string& name, double radius) {
    const fs::path path = short_scene(dir, name);
    std::ofstream(path, std::ios::app) << "\n[[collider]]\nshape = \"sphere\"\ncenter = [0.0, -50.0, 3.0]\nradius = "
                                       << radius << "\nstiffness = 1e6\n";
    return path;
  };
  const fs::path sphere_cache = dir / "sphere.cache";
  ASSERT_EQ(run_myofem("simulate " + quoted(with_sphere("sphere.toml", 5.0)) + " --cache " + quoted(sphere_cache),
                       ::testing::TempDir()).exit_code, 0);
  expect_refused(with_sphere("bigger_sphere.toml", 6.0), sphere_cache, "another collider", out);
  expect_refused(scene, sphere_cache, "no collider", out);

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
  // a version 1 file: the same bytes (no joint values, J = 0 was reserved),
  // with a valid checksum (it starts after the version); and a future version
  for (const char v : {char{1}, char{3}}) {
    std::string version = bytes;
    version[8] = v;
    const fs::path path = damaged("version" + std::to_string(int(v)) + ".cache", version);
    expect_refused(scene, path, "format version " + std::to_string(int(v)), out);
    const auto r = run_myofem("render " + quoted(scene) + " --from-cache " + quoted(path) + " --size 32x18 -o " + quoted(out),
                              ::testing::TempDir());
    EXPECT_NE(r.err.find("format version " + std::to_string(int(v)) + "; this myofem reads version 2"), std::string::npos)
        << r.err;
  }

  // the cache itself still renders
  const auto ok = run_myofem("render " + quoted(scene) + " --from-cache " + quoted(cache) + " --frames 0:1 --size 32x18 -o " +
                                 quoted(out),
                             ::testing::TempDir());
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(TrajectoryCache, SimulateNeedsCsvOrCache) {
  const ScratchDir scratch("cache_cli");
  const fs::path& dir = scratch.path();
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

namespace {

long json_count(const std::string& json, const std::string& key) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(json, m, std::regex("\"" + key + "\": ([0-9]+)"))) << json;
  return std::stol(m[1]);
}

}  // namespace

// The layout documented in io/trajectory_cache.hpp and README.md, read here
// field by field with a checksum computed here; counts from `myofem info`.
TEST(TrajectoryCache, TheFileIsLaidOutAsDocumented) {
  const ScratchDir scratch("cache_layout");
  const fs::path& dir = scratch.path();
  const fs::path scene = short_scene(dir, "short.toml"), cache = dir / "clip.cache";
  ASSERT_EQ(run_myofem("simulate " + quoted(scene) + " --cache " + quoted(cache), ::testing::TempDir()).exit_code, 0);
  const auto info = run_myofem("info " + quoted(scene), ::testing::TempDir());
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const long nodes = json_count(info.out, "nodes"), fibers = json_count(info.out, "fibers");
  const long free_dofs = json_count(info.out, "free_dofs"), frames = myofem::testing::short_clip_frames;

  const std::string bytes = read_text(cache.string());
  ASSERT_GE(bytes.size(), 80u);
  EXPECT_EQ(bytes.substr(0, 8), "MYOFEMTC");
  EXPECT_EQ(little_endian<std::uint32_t>(bytes, 8), 2u);
  std::uint64_t fnv = 0xcbf29ce484222325ULL;
  for (std::size_t i = 24; i < bytes.size(); ++i) fnv = (fnv ^ static_cast<unsigned char>(bytes[i])) * 0x100000001b3ULL;
  EXPECT_EQ(little_endian<std::uint64_t>(bytes, 16), fnv);
  EXPECT_EQ(little_endian<std::uint64_t>(bytes, 24), bytes.size());
  EXPECT_EQ(little_endian<double>(bytes, 40), 100.0);
  EXPECT_EQ(little_endian<double>(bytes, 48), 0.9);
  EXPECT_EQ(little_endian<std::uint32_t>(bytes, 56), static_cast<std::uint32_t>(nodes));
  EXPECT_EQ(little_endian<std::uint32_t>(bytes, 60), static_cast<std::uint32_t>(3 * nodes));
  EXPECT_EQ(little_endian<std::uint32_t>(bytes, 64), static_cast<std::uint32_t>(free_dofs));
  EXPECT_EQ(little_endian<std::uint32_t>(bytes, 68), static_cast<std::uint32_t>(fibers));
  EXPECT_EQ(little_endian<std::uint32_t>(bytes, 72), static_cast<std::uint32_t>(frames));
  EXPECT_EQ(little_endian<std::uint32_t>(bytes, 76), 0u) << "no joint values without a dynamic [joint]";
  EXPECT_EQ(bytes.size(), static_cast<std::size_t>(80 + 8 * frames + frames * 8 * (1 + 9 * nodes + fibers)));
  for (long k = 0; k < frames; ++k) EXPECT_NEAR(little_endian<double>(bytes, 80 + 8 * k), k / 100.0, 1e-12) << k;
  // frame 0 starts from rest, relaxed; the last one is fully activated and has moved
  const std::size_t records = 80 + 8 * frames, record = 8 * (1 + 9 * nodes + fibers);
  EXPECT_EQ(little_endian<double>(bytes, records), 0.0);
  for (long i = 0; i < 3 * nodes; ++i) ASSERT_EQ(little_endian<double>(bytes, records + 8 + 8 * i), 0.0) << i;
  const std::size_t last = records + (frames - 1) * record;
  EXPECT_EQ(little_endian<double>(bytes, last), 1.0);
  double largest = 0.0, tension = 0.0;
  for (long i = 0; i < 3 * nodes; ++i) largest = std::max(largest, std::abs(little_endian<double>(bytes, last + 8 + 8 * i)));
  for (long f = 0; f < fibers; ++f) tension = std::max(tension, little_endian<double>(bytes, last + 8 + 8 * 9 * nodes + 8 * f));
  EXPECT_GT(largest, 0.01);
  EXPECT_GT(tension, 1e3);
}
