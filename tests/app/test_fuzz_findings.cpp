// Every input the fuzzers (tools/fuzz.sh) found crashing, hanging or
// failing a harness check, kept under tests/data/fuzz/<target>/, replayed
// through the real command: exit 0, or 2 with one clear `error:` line (1 for
// a computation that fails), within a minute, never a signal.
//   inp_reader/        .inp decks: `info` of a scene whose [mesh] is the deck
//   scene/             scenes (their ../assets is the repository's): `static`
//   trajectory_cache/  caches (checksums as the harness wrote them): `export
//                      --from-cache` with the fuzzer's seed scene, at a peak
//                      of at most 200 MB resident (a header claiming hundreds
//                      of megabytes must not cost them)
//   surface/           surfaces, named with their format's extension: `render`
//                      of a block with the surface embedded
//   cage/              surfaces, named the same way: `cage --bricks 2x2x4`

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "short_clip.hpp"

namespace fs = std::filesystem;
using myofem::testing::quoted;
using myofem::testing::last_line;
using myofem::testing::run_myofem;
using myofem::testing::ScratchDir;

namespace {

const fs::path findings_dir = fs::path(MYOFEM_TEST_DATA_DIR) / "fuzz";

std::vector<std::string> findings() {
  std::vector<std::string> files;
  std::error_code error;
  for (const auto& target : fs::directory_iterator(findings_dir, error))
    if (target.is_directory())
      for (const auto& file : fs::directory_iterator(target.path()))
        if (file.is_regular_file() && file.path().filename() != "README.md")
          files.push_back(fs::relative(file.path(), findings_dir).string());
  std::sort(files.begin(), files.end());
  return files;
}

class FuzzFinding : public ::testing::TestWithParam<std::string> {};

const char* const block =
    "[mesh]\ngenerator = \"box\"\nsize = [2.0, 2.0, 2.0]\ndivisions = [2, 2, 2]\norigin = [-1.0, -1.0, -1.0]\n"
    "[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.3\ndensity = 1.0\n";

}  // namespace

TEST_P(FuzzFinding, ReplaysThroughTheCommandWithAClearEnd) {
  const fs::path finding = findings_dir / GetParam();
  const std::string target = fs::path(GetParam()).parent_path().string();
  std::string name = GetParam();
  std::replace(name.begin(), name.end(), '/', '_');
  const ScratchDir dir("fuzz_finding_" + name);
  std::string args, limits;
  if (target == "inp_reader") {
    const fs::path scene = dir.path() / "deck.toml";
    std::ofstream(scene) << "[mesh]\nfile = \"" << finding.string()
                         << "\"\n[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.3\n"
                            "density = 1.0\n";
    args = "info " + quoted(scene);
  } else if (target == "scene") {
    // beside an assets folder, as the harness had it
    fs::create_directories(dir.path() / "scenes");
    fs::create_directory_symlink(fs::path(MYOFEM_SOURCE_DIR) / "assets", dir.path() / "assets");
    const fs::path scene = dir.path() / "scenes" / "fuzz.toml";
    fs::copy_file(finding, scene);
    args = "static " + quoted(scene);
  } else if (target == "trajectory_cache") {
    const fs::path scene = fs::path(MYOFEM_SOURCE_DIR) / "tests/fuzz/seeds/trajectory_cache/tiny.toml";
    args = "export " + quoted(scene) + " --from-cache " + quoted(finding) + " --obj " + quoted(dir.path() / "clip.obj");
    // GNU time's peak resident set (ASan's shadow memory and quarantine make it another figure)
    if (!std::getenv("ASAN_OPTIONS")) limits = "/usr/bin/time -f %M -o " + quoted(dir.path() / "peak_rss_kb") + " ";
  } else if (target == "surface") {
    const fs::path scene = dir.path() / "surface.toml";
    std::ofstream(scene) << block << "[[surface]]\nfile = \"" << finding.string() << "\"\n";
    args = "render " + quoted(scene) + " --frames 0:1 --size 16x16 -o " + quoted(dir.path() / "frames");
  } else if (target == "cage") {
    args = "cage " + quoted(finding) + " --bricks 2x2x4 -o " + quoted(dir.path() / "cage");
  } else {
    FAIL() << "a finding of no known target: " << GetParam();
  }
  // a hang is a finding too: a minute is far more than any of these needs
  const auto r = run_myofem(args, dir.path().string(), limits + "timeout -s KILL 60");
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 2) << "exit " << r.exit_code << "\n" << r.err;
  if (r.exit_code != 0) {
    EXPECT_EQ(last_line(r.err).rfind("error: ", 0), 0u) << r.err;
  }
  if (std::ifstream rss(dir.path() / "peak_rss_kb"); rss) {
    // its last word (a failing command's status comes first)
    std::string word, kilobytes;
    while (rss >> word) kilobytes = word;
    ASSERT_FALSE(kilobytes.empty());
    EXPECT_LT(std::stol(kilobytes), 200000) << "peak resident set, kB";
  }
}

INSTANTIATE_TEST_SUITE_P(Findings, FuzzFinding, ::testing::ValuesIn(findings()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FuzzFinding);
