// [reduction] on unusual and malformed scenes, through the real command: a
// cutoff below every mode, more modes than any model holds, a training run
// that fails, an experiment that integrates the full model. Each ends as the
// command-line contract says (exit 2 and one `error: <file>:<line>:` line for
// bad input, exit 1 naming the failing computation), never a crash.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "run_command.hpp"
#include "short_clip.hpp"

namespace fs = std::filesystem;
using myofem::testing::read_numeric_csv;
using myofem::testing::read_text;
using myofem::testing::run_myofem;
using myofem::testing::ScratchDir;

namespace {

std::string q(const fs::path& path) { return myofem::testing::quoted(path); }

std::string last_line(const std::string& text) {
  std::string trimmed = text;
  while (!trimmed.empty() && trimmed.back() == '\n') trimmed.pop_back();
  const auto at = trimmed.rfind('\n');
  return at == std::string::npos ? trimmed : trimmed.substr(at + 1);
}

/// The line of `text` (1-based) that starts with `start`.
int line_of(const std::string& text, const std::string& start) {
  std::stringstream lines(text);
  int number = 1;
  for (std::string line; std::getline(lines, line); ++number)
    if (line.rfind(start, 0) == 0) return number;
  return -1;
}

/// scenes/<scene> over `duration` s, with asset paths absolute and `reduction` as its [reduction] table.
std::string reduced_scene(const ScratchDir& dir, const std::string& scene, const std::string& duration,
                          const std::string& reduction) {
  std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/" + scene);
  text = std::regex_replace(text, std::regex("\\n\\[reduction\\]\\n(modes = 30.*\\n)?"), "\n");
  text = std::regex_replace(text, std::regex("\\nduration = [0-9.]+"), "\nduration = " + duration);
  text = std::regex_replace(text, std::regex("\\.\\./assets/"), std::string(MYOFEM_SOURCE_DIR) + "/assets/");
  const fs::path path = dir.path() / "scene.toml";
  std::ofstream(path) << text << "\n[reduction]\n" << reduction << "\n";
  return path.string();
}

}  // namespace

// a cutoff below the lowest mode (the default, twice the fps, at a low fps too)
// kept no mode and read past an empty pool: it keeps the lowest excited one
TEST(ReductionEdges, ACutoffBelowEveryModeKeepsTheLowestExcitedMode) {
  const ScratchDir dir("reduction_cutoff");
  const std::string scene = reduced_scene(dir, "frog_sag_reduced.toml", "0.3", "cutoff_hz = 0.001");
  const fs::path csv = dir.path() / "sag.csv";
  const auto r = run_myofem("simulate " + q(scene) + " --csv " + q(csv) + " --stats", dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // the frog's lowest excited mode is at 5.0 Hz (`myofem modes`), far above the cutoff
  EXPECT_NE(r.err.find("(1 modes up to "), std::string::npos) << r.err;
  std::string header;
  const auto rows = read_numeric_csv(csv.string(), header);
  EXPECT_EQ(rows.size(), 31u);  // 0.3 s every 0.01 s
}

// more modes than the model has free DOFs: its count, not "must be >= 1"
TEST(ReductionEdges, MoreModesThanFreeDofsIsRefusedWithTheirCount) {
  const ScratchDir dir("reduction_modes");
  const std::string scene = reduced_scene(dir, "frog_sag_reduced.toml", "0.3", "modes = 1000000000");
  const fs::path csv = dir.path() / "sag.csv";
  const auto r = run_myofem("simulate " + q(scene) + " --csv " + q(csv), dir.path().string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const int table = line_of(read_text(scene), "[reduction]");
  EXPECT_EQ(last_line(r.err), "error: " + scene + ":" + std::to_string(table) +
                                  ": [reduction] modes = 1000000000: the model has only 168 free DOFs");
  EXPECT_FALSE(fs::exists(csv));
}

// the training run's CVODE failure is the basis build's, before the clip's first frame: it says so
TEST(ReductionEdges, AFailingTrainingRunSaysItWasTheTrainingRun) {
  const ScratchDir dir("reduction_training");
  const std::string scene = reduced_scene(dir, "frog_sag_reduced.toml", "0.3",
                                          "modes = 30\ntraining_duration = 0.2\ntraining_rtol = 1e-20");
  const fs::path csv = dir.path() / "sag.csv";
  const auto r = run_myofem("simulate " + q(scene) + " --csv " + q(csv), dir.path().string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string line = last_line(r.err);
  EXPECT_EQ(line.rfind("error: the training run of the full model ([reduction] training_duration) failed: "
                       "integration failed at t = ",
                       0),
            0u)
      << line;
  EXPECT_NE(line.find("CV_TOO_MUCH_ACC"), std::string::npos) << line;
}

// quick-release integrates the full model: a [reduction] is refused, not silently ignored
TEST(ReductionEdges, QuickReleaseRefusesAReducedScene) {
  const ScratchDir dir("reduction_quick_release");
  const std::string scene = reduced_scene(dir, "frog_quick_release.toml", "1.0", "modes = 10");
  const fs::path csv = dir.path() / "release.csv";
  const auto r = run_myofem("experiment quick-release " + q(scene) + " --csv " + q(csv), dir.path().string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const int table = line_of(read_text(scene), "[reduction]");
  const std::string line = last_line(r.err);
  EXPECT_EQ(line.rfind("error: " + scene + ":" + std::to_string(table) + ": [reduction]: experiment quick-release "
                                                                         "integrates the full model",
                       0),
            0u)
      << line;
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_FALSE(fs::exists(dir.path() / "release_no_force_velocity.csv"));
}
