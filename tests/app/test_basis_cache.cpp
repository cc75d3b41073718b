// A reduced basis kept across runs ([reduction] basis_cache, model/kept_basis.hpp)
// through the real command: a rerun reads it instead of building it
// (--profile shows no eigen-solve) and writes the same bytes (CSV,
// --displacements, the trajectory cache) as a run that built its own; a model
// changed in what decides the basis rebuilds it, a rerun with another
// duration does not; a corrupted or truncated file is rebuilt with a warning
// naming it; a place where it cannot be kept warns and the run goes on.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.hpp"
#include "short_clip.hpp"

using myofem::testing::quoted;
using myofem::testing::read_text;
using myofem::testing::run_myofem;
using myofem::testing::ScratchDir;
namespace fs = std::filesystem;

namespace {

/// The short frog clip with [reduction] `keys` (and `edits`, regex replacements) at dir/name.
fs::path reduced_scene(const fs::path& dir, const std::string& name, const std::string& keys,
                       const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  const fs::path path = myofem::testing::short_scene(dir, name, edits);
  std::ofstream(path, std::ios::app) << "\n[reduction]\n" << keys << "\n";
  return path;
}

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

myofem::testing::CommandResult simulate(const fs::path& scene, const std::string& outputs, const fs::path& dir) {
  return run_myofem("simulate " + quoted(scene) + " " + outputs + " --stats --profile", dir.string());
}

}  // namespace

TEST(BasisCache, ARerunReadsTheBasisAndWritesTheSameBytes) {
  for (const std::string keys : {"modes = 8", "modes = 8\ncubature_tolerance = 0.01"}) {
    SCOPED_TRACE(keys);
    const ScratchDir dir("basis_cache_rerun");
    const fs::path d = dir.path();
    const fs::path kept_scene = reduced_scene(d, "frog.toml", keys);
    const fs::path unkept_scene = reduced_scene(d, "unkept.toml", keys + "\nbasis_cache = false");
    const fs::path kept = d / "frog.basis";

    // a run that keeps nothing: its basis built for the CSVs and again for the cache
    const auto none = simulate(unkept_scene,
                               "--csv " + quoted(d / "n.csv") + " --displacements " + quoted(d / "n_u.csv") +
                                   " --cache " + quoted(d / "n.cache"),
                               d);
    ASSERT_EQ(none.exit_code, 0) << none.err;
    EXPECT_FALSE(fs::exists(d / "unkept.basis"));

    // the first run builds it and keeps it beside the scene
    const auto first = simulate(kept_scene, "--cache " + quoted(d / "first.cache"), d);
    ASSERT_EQ(first.exit_code, 0) << first.err;
    EXPECT_TRUE(has(first.err, "reduction: built in ")) << first.err;
    EXPECT_TRUE(has(first.err, "kept in " + kept.string())) << first.err;
    EXPECT_TRUE(has(first.err, "profile: reduction.eigen")) << first.err;
    EXPECT_FALSE(has(first.err, "warning")) << first.err;
    ASSERT_TRUE(fs::exists(kept));

    // the rerun reads it: no build, no eigen-solve
    const auto again = simulate(kept_scene,
                                "--csv " + quoted(d / "s.csv") + " --displacements " + quoted(d / "s_u.csv") +
                                    " --cache " + quoted(d / "again.cache"),
                                d);
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_TRUE(has(again.err, "reduction: read from " + kept.string() + " in ")) << again.err;
    EXPECT_TRUE(has(again.err, "profile: reduction.read ")) << again.err;
    for (const char* section : {"profile: reduction.build", "profile: reduction.eigen", "profile: reduction.equilibrium"})
      EXPECT_FALSE(has(again.err, section)) << section << "\n" << again.err;
    if (has(keys, "cubature")) {
      EXPECT_TRUE(has(again.err, "reduction: cubature of ")) << again.err;
    }
    EXPECT_FALSE(has(again.err, "warning")) << again.err;

    // the same bytes as the runs that built their basis
    EXPECT_TRUE(bytes_of(d / "s.csv") == bytes_of(d / "n.csv"));
    EXPECT_TRUE(bytes_of(d / "s_u.csv") == bytes_of(d / "n_u.csv"));
    EXPECT_TRUE(bytes_of(d / "first.cache") == bytes_of(d / "n.cache"));
    EXPECT_TRUE(bytes_of(d / "again.cache") == bytes_of(d / "n.cache"));
    EXPECT_GT(bytes_of(d / "n_u.csv").size(), 1000u);
  }
}

TEST(BasisCache, WhatDecidesTheBasisRebuildsItAndTheDurationDoesNot) {
  const ScratchDir dir("basis_cache_key");
  const fs::path d = dir.path();
  const std::string keys = "modes = 8";
  const fs::path kept = d / "frog.basis";
  const std::string csv = "--csv " + quoted(d / "out.csv");
  ASSERT_EQ(simulate(reduced_scene(d, "frog.toml", keys), csv, d).exit_code, 0);

  // another duration, camera and activation after t = 0: read
  const auto longer = simulate(reduced_scene(d, "frog.toml", keys,
                                             {{"\nduration = 0\\.9", "\nduration = 0.7"},
                                              {"\\[0\\.35, 1\\.0\\]", "[0.4, 0.8]"},
                                              {"\n\\[render\\]\n", "\n[camera]\neye = [13.0, 2.5, 3.0]\n\n[render]\n"}}),
                               csv, d);
  ASSERT_EQ(longer.exit_code, 0) << longer.err;
  EXPECT_TRUE(has(longer.err, "reduction: read from " + kept.string())) << longer.err;

  // each of these decides the basis: rebuilt (silently: an edited scene is the
  // ordinary way a kept basis goes out of date), and kept for the next run
  const std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> changes = {
      {"the mesh", {{"divisions = \\[1, 1, 4\\]", "divisions = [1, 1, 5]"}}},
      {"the material", {{"youngs_modulus = 1000\\.0", "youngs_modulus = 1200.0"}}},
      {"the activation at t = 0", {{"activation = \\[\\[0\\.0, 0\\.0\\]", "activation = [[0.0, 0.05]"}}},
  };
  for (const auto& [what, edits] : changes) {
    SCOPED_TRACE(what);
    const fs::path scene = reduced_scene(d, "frog.toml", keys, edits);
    const auto changed = simulate(scene, csv, d);
    ASSERT_EQ(changed.exit_code, 0) << changed.err;
    EXPECT_FALSE(has(changed.err, "warning")) << changed.err;
    EXPECT_TRUE(has(changed.err, "reduction: built in ")) << changed.err;
    const auto rerun = simulate(scene, csv, d);
    EXPECT_TRUE(has(rerun.err, "reduction: read from ")) << rerun.err;
    EXPECT_FALSE(has(rerun.err, "warning")) << rerun.err;
  }
  for (const std::string other : {"modes = 9", "modes = 8\ncubature_tolerance = 0.01", "modes = 8\nmodal_derivatives = 4"}) {
    SCOPED_TRACE(other);
    const auto changed = simulate(reduced_scene(d, "frog.toml", other), csv, d);
    ASSERT_EQ(changed.exit_code, 0) << changed.err;
    EXPECT_FALSE(has(changed.err, "warning")) << changed.err;
    EXPECT_TRUE(has(changed.err, "profile: reduction.eigen")) << changed.err;
  }
}

TEST(BasisCache, ACorruptedOrTruncatedFileIsRebuiltWithAWarning) {
  const ScratchDir dir("basis_cache_damaged");
  const fs::path d = dir.path();
  const fs::path scene = reduced_scene(d, "frog.toml", "modes = 8");
  const fs::path kept = d / "frog.basis";
  ASSERT_EQ(simulate(scene, "--csv " + quoted(d / "built.csv"), d).exit_code, 0);
  const std::string good = bytes_of(kept);
  ASSERT_GT(good.size(), 1000u);

  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x01);
  for (const auto& [damage, bytes, why] : {std::tuple<std::string, std::string, std::string>{"a flipped bit", flipped, "corrupted kept basis"},
                                           {"cut short", good.substr(0, good.size() / 3), "truncated"},
                                           {"empty", "", "not a myofem kept basis"}}) {
    SCOPED_TRACE(damage);
    std::ofstream(kept, std::ios::binary | std::ios::trunc) << bytes;
    const auto r = simulate(scene, "--csv " + quoted(d / "rebuilt.csv"), d);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(has(r.err, "warning: " + kept.string() + ": ")) << r.err;
    EXPECT_TRUE(has(r.err, why) && has(r.err, "; the basis is rebuilt\n")) << r.err;
    EXPECT_TRUE(has(r.err, "profile: reduction.eigen")) << r.err;
    EXPECT_TRUE(bytes_of(d / "rebuilt.csv") == bytes_of(d / "built.csv"));
    // kept afresh, whole: the next run reads it
    const auto next = simulate(scene, "--csv " + quoted(d / "next.csv"), d);
    EXPECT_TRUE(has(next.err, "reduction: read from ")) << next.err;
    EXPECT_FALSE(has(next.err, "warning")) << next.err;
  }
}

TEST(BasisCache, WhereItCannotBeKeptAWarningSaysSoAndTheRunGoesOn) {
  const ScratchDir dir("basis_cache_unwritable");
  const fs::path d = dir.path();
  const fs::path nowhere = d / "no such directory" / "frog.basis";
  const fs::path scene = reduced_scene(d, "frog.toml", "modes = 8\nbasis_cache = \"" + nowhere.string() + "\"");
  for (int run = 0; run < 2; ++run) {
    const auto r = simulate(scene, "--csv " + quoted(d / "out.csv"), d);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(has(r.err, "warning: " + nowhere.string() + ": the basis cannot be kept (")) << r.err;
    EXPECT_TRUE(has(r.err, "it is rebuilt at every run")) << r.err;
    EXPECT_TRUE(has(r.err, "reduction: built in ")) << r.err;
    EXPECT_TRUE(fs::exists(d / "out.csv"));
  }
  EXPECT_FALSE(fs::exists(nowhere));
  EXPECT_FALSE(fs::exists(d / "frog.basis"));

  // a directory, a device or a FIFO (which would block the run) is neither read nor written
  const fs::path fifo = d / "frog.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const fs::path& other : {d, fs::path("/dev/null"), fifo}) {
    const fs::path odd = reduced_scene(d, "odd.toml", "modes = 8\nbasis_cache = \"" + other.string() + "\"");
    const auto r = simulate(odd, "--csv " + quoted(d / "odd.csv"), d);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(has(r.err, "warning: " + other.string() + ": not a regular file; the basis is built and not kept\n"))
        << r.err;
    EXPECT_TRUE(has(r.err, "reduction: built in ")) << r.err;
  }
}
