#pragma once
// frog_sag shortened for the cache and export tests: 0.9 s at 100 fps (91
// frames), activated at 0.3 s so the fibers pull within the clip.

#include <gtest/gtest.h>
#include <unistd.h>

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

/// A new empty directory TempDir/<name>_<pid> (the pid: other checkouts may
/// run the same tests in the same /tmp at the same time), removed again when
/// the test passed (kept to look at when it failed).
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : m_path(std::filesystem::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(m_path);
    std::filesystem::create_directories(m_path);
  }
  ~ScratchDir() {
    std::error_code ignored;
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(m_path, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return m_path; }
  operator const std::filesystem::path&() const { return m_path; }

 private:
  std::filesystem::path m_path;
};

inline std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// Edits for short_scene that give the clip a [camera] and no overlay: then
/// no frame's look depends on the whole clip, and `render` draws each frame
/// as soon as it is simulated (tests of the simulation thread and of
/// failures mid-clip).
inline std::vector<std::pair<std::string, std::string>> streaming_edits() {
  return {{"\\n\\[render\\]\\n", "\n[camera]\neye = [13.0, 2.5, 3.0]\ntarget = [0.0, -0.4, 3.0]\nfov_deg = 38.0\n\n[render]\n"},
          {"\\noverlay = true", "\noverlay = false"}};
}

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
