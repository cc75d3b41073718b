// Progress of the long commands on stderr, through the real command: on a
// terminal (MYOFEM_PROGRESS=terminal stands in for one) a bar redrawn in
// place with the simulated time over the duration, the steps and an ETA,
// its line ended at the finish; in a log (stderr a file, as here) a plain
// line every MYOFEM_PROGRESS_INTERVAL seconds, none for a run shorter than
// the default interval. simulate, static (load steps), both experiments,
// cage (its stages: the surface loaded, caged, each bone attached) and a
// render that simulates its whole clip first.

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "short_clip.hpp"

using myofem::testing::quoted;
using myofem::testing::run_myofem;
using myofem::testing::ScratchDir;

namespace {

std::vector<std::string> lines_starting(const std::string& text, const std::string& prefix) {
  std::vector<std::string> found;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) found.push_back(line);
  return found;
}

const std::string scenes = std::string(MYOFEM_SOURCE_DIR) + "/scenes/";
const std::string assets = std::string(MYOFEM_SOURCE_DIR) + "/assets/";

}  // namespace

TEST(Progress, ABarOnATerminal) {
  const ScratchDir dir("progress_terminal");
  const auto scene = myofem::testing::short_scene(dir, "clip.toml");
  const auto r = run_myofem("simulate " + quoted(scene) + " --csv " + quoted(dir.path() / "rows.csv"), dir.path().string(),
                            "MYOFEM_PROGRESS=terminal");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // redrawn in place: carriage returns, the last state 0.9 of 0.9 s with its steps, then a newline
  EXPECT_NE(r.err.find("\rsimulate ["), std::string::npos) << r.err;
  const std::size_t last = r.err.rfind('\r');
  ASSERT_NE(last, std::string::npos);
  const std::string final_state = r.err.substr(last + 1, r.err.find('\n', last) - last - 1);
  EXPECT_TRUE(std::regex_search(final_state, std::regex(R"(\[#+\] 0\.9/0\.9 s, [1-9][0-9]* steps, 0:[0-9]{2} elapsed, ETA 0:00)")))
      << final_state;
  EXPECT_NE(r.err.find('\n', last), std::string::npos) << "the bar's line is not ended";
}

TEST(Progress, PlainLinesInALogAtTheInterval) {
  const ScratchDir dir("progress_log");
  const auto scene = myofem::testing::short_scene(dir, "clip.toml");
  const std::string csv = " --csv " + quoted(dir.path() / "out.csv");
  // every report (interval 0): the simulated time grows line after line
  const auto r = run_myofem("simulate " + quoted(scene) + csv, dir.path().string(),
                            "MYOFEM_PROGRESS=log MYOFEM_PROGRESS_INTERVAL=0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);
  const auto lines = lines_starting(r.err, "simulate: ");
  ASSERT_GT(lines.size(), 50u) << r.err;
  double previous = -1.0;
  for (const std::string& line : lines) {
    std::smatch m;
    ASSERT_TRUE(std::regex_search(line, m, std::regex(R"(^simulate: ([0-9.e+-]+)/0\.9 s, [0-9]+ steps, .* ETA .* \([0-9]+%\)$)")))
        << line;
    EXPECT_GE(std::stod(m[1]), previous) << line;
    previous = std::stod(m[1]);
  }
  EXPECT_DOUBLE_EQ(previous, 0.9);
  // the default interval (10 s) is longer than this run: a log of a short run has no progress lines
  const auto quiet = run_myofem("simulate " + quoted(scene) + csv, dir.path().string());
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_TRUE(lines_starting(quiet.err, "simulate: ").empty()) << quiet.err;
}

TEST(Progress, StaticExperimentsCageAndAFramedRenderReportToo) {
  const ScratchDir dir("progress_commands");
  const std::string env = "MYOFEM_PROGRESS=log MYOFEM_PROGRESS_INTERVAL=0";
  struct Case {
    std::string command, prefix;
  };
  const auto clip = myofem::testing::short_scene(dir, "clip.toml");
  for (const Case& c :
       {Case{"static " + quoted(clip) + " --csv " + quoted(dir.path() / "static.csv"), "static equilibrium: "},
        Case{"experiment tension-length '" + scenes + "frog_tension_length.toml' --csv " + quoted(dir.path() / "tl.csv") +
                 " --lengths 4",
             "tension-length: "},
        Case{"experiment quick-release '" + scenes + "frog_quick_release.toml' --csv " + quoted(dir.path() / "qr.csv"),
             "quick-release, with force-velocity: "},
        Case{"cage '" + assets + "own_muscle.obj' --attach '" + assets + "own_bone.obj:0.5' -o " + quoted(dir.path() / "cage"),
             "cage: 3/3 stages, 4 steps, "},
        Case{"render " + quoted(clip) + " --frames 0:1 --size 64x36 -o " + quoted(dir.path() / "frames"),
             "simulate (the whole clip, before drawing): "}}) {
    const auto r = run_myofem(c.command, dir.path().string(), env);
    ASSERT_EQ(r.exit_code, 0) << c.command << "\n" << r.err;
    const auto lines = lines_starting(r.err, c.prefix);
    ASSERT_FALSE(lines.empty()) << c.command << "\n" << r.err;
    EXPECT_NE(lines.back().find("(100%)"), std::string::npos) << lines.back();
    EXPECT_NE(lines.back().find(" steps, "), std::string::npos) << lines.back();
  }
}
