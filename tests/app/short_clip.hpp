#pragma once
// frog_sag shortened for the cache and export tests: 0.9 s at 100 fps (91
// frames), activated at 0.3 s so the fibers pull within the clip.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "run_command.hpp"

namespace myofem::testing {

inline const std::string frog_sag_scene = std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_sag.toml";
inline constexpr int short_clip_frames = 91;

inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// Writes the short clip to dir/name, with each regex `edits` replacement applied too.
inline std::filesystem::path short_scene(const std::filesystem::path& dir, const std::string& name,
                                         const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string text = read_text(frog_sag_scene);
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
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace myofem::testing
