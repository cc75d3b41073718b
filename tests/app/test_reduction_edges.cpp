// [reduction] on unusual and malformed scenes, through the real command: a
// cutoff below every mode, more modes than any model holds, a training run
// that fails, an experiment that integrates the full model. Each ends as the
// command-line contract says (exit 2 and one `error: <file>:<line>:` line for
// bad input, exit 1 naming the failing computation), never a crash. And the
// parts of #17 no other test ran: the modes cutoff_hz (and its default) keeps,
// a reduced model in contact with a collider and on a kinematic [joint], each
// against the full model.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "run_command.hpp"
#include "short_clip.hpp"

namespace fs = std::filesystem;
using myofem::testing::read_numeric_csv;
using myofem::testing::read_text;
using myofem::testing::last_line;
using myofem::testing::run_myofem;
using myofem::testing::ScratchDir;

namespace {

std::string q(const fs::path& path) { return myofem::testing::quoted(path); }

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

namespace {

/// "N modes up to F Hz" of --stats' basis line: {N, F}; {-1, 0} when absent.
std::pair<int, double> kept_modes(const std::string& stats) {
  std::smatch m;
  if (!std::regex_search(stats, m, std::regex("reduction: basis [0-9]+ \\(([0-9]+) modes up to ([0-9.e+-]+) Hz")))
    return {-1, 0.0};
  return {std::stoi(m[1]), std::stod(m[2])};
}

std::pair<int, double> kept_modes_of(const ScratchDir& dir, const std::string& reduction) {
  const std::string scene = reduced_scene(dir, "frog_sag_reduced.toml", "0.05", reduction);
  const auto r = run_myofem("simulate " + q(scene) + " --csv " + q(dir.path() / "sag.csv") + " --stats",
                            dir.path().string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return kept_modes(r.err);
}

}  // namespace

// cutoff_hz keeps the excited modes below it, all of them: as many as `modes = N`
// keeps, the highest below the cutoff and the next excited one above it; and
// without modes or cutoff_hz the cutoff is twice [render] fps (the frog's 30)
TEST(ReductionEdges, CutoffKeepsEveryExcitedModeBelowItAndDefaultsToTwiceTheFps) {
  const ScratchDir dir("reduction_cutoff_modes");
  for (const auto& [table, cutoff] : {std::pair<std::string, double>{"cutoff_hz = 20.0", 20.0}, {"", 60.0}}) {
    const auto [count, highest] = kept_modes_of(dir, table);
    ASSERT_GT(count, 1) << table;
    EXPECT_LT(highest, cutoff) << table;
    const auto same = kept_modes_of(dir, "modes = " + std::to_string(count));
    EXPECT_EQ(same.first, count) << table;
    EXPECT_DOUBLE_EQ(same.second, highest) << table;
    const auto one_more = kept_modes_of(dir, "modes = " + std::to_string(count + 1));
    EXPECT_EQ(one_more.first, count + 1) << table;
    EXPECT_GE(one_more.second, cutoff) << table;
  }
}

namespace {

/// `simulate`'s --csv (with --nset) and --displacements rows of `scene`.
struct SimulateRun {
  std::vector<std::vector<double>> rows, nodal;
  std::string header, err;
};
SimulateRun simulate(const ScratchDir& dir, const std::string& scene, const std::string& name, const std::string& flags) {
  SimulateRun run;
  const fs::path csv = dir.path() / (name + ".csv"), nodal = dir.path() / (name + "_u.csv");
  const auto r = run_myofem("simulate " + q(scene) + " --csv " + q(csv) + " --displacements " + q(nodal) + " --stats " +
                                flags,
                            dir.path().string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  run.err = r.err;
  if (r.exit_code != 0) return run;
  run.rows = read_numeric_csv(csv.string(), run.header);
  std::string nodal_header;
  run.nodal = read_numeric_csv(nodal.string(), nodal_header);
  return run;
}

/// The largest nodal displacement difference over the outputs, and the largest displacement of `reference`, cm.
std::pair<double, double> largest_nodal_error(const SimulateRun& run, const SimulateRun& reference) {
  EXPECT_EQ(run.nodal.size(), reference.nodal.size());
  double error = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < std::min(run.nodal.size(), reference.nodal.size()); ++k)
    for (std::size_t i = 1; i + 2 < reference.nodal[k].size(); i += 3) {
      double d2 = 0.0, u2 = 0.0;
      for (std::size_t c = 0; c < 3; ++c) {
        d2 += std::pow(run.nodal[k][i + c] - reference.nodal[k][i + c], 2);
        u2 += std::pow(reference.nodal[k][i + c], 2);
      }
      error = std::max(error, std::sqrt(d2));
      largest = std::max(largest, std::sqrt(u2));
    }
  return {error, largest};
}

}  // namespace

// contact is projected too: a soft block hanging from its top, pulled onto a
// plane 0.05 cm below it (test_contact.cpp's), stays out of it as the full
// model does (penetration under its total load over k, 0.023 cm, and 1% of an
// element edge) and rests where the full model rests
TEST(ReductionEdges, AReducedBlockFallingOntoAPlaneStaysOutOfItAsTheFullOneDoes) {
  const ScratchDir dir("reduction_contact");
  const std::string block =
      "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 2.0]\ndivisions = [2, 2, 2]\norigin = [-0.5, -0.5, 0.0]\n"
      "[material]\nmodel = \"linear\"\nyoungs_modulus = 1e5\npoisson_ratio = 0.3\ndensity = 1.0\n"
      "[gravity]\nacceleration = [0.0, 0.0, -980.0]\n[[fixed]]\nnset = \"ZMAX\"\n"
      "[[nodal_load]]\nnset = \"ZMIN\"\nforce = [0.0, 0.0, -1000.0]\n[damping]\nmass = 40.0\n"
      "[simulation]\nduration = 0.1\noutput_interval = 0.01\nrtol = 1e-4\natol = 1e-5\n"
      "[[collider]]\nname = \"floor\"\nshape = \"plane\"\npoint = [0.0, 0.0, -0.05]\nnormal = [0.0, 0.0, 1.0]\n"
      "stiffness = 1e6\nmargin = 0.002\ndamping = 300.0\n";
  const std::string full_scene = (dir.path() / "full.toml").string();
  const std::string reduced_scene = (dir.path() / "reduced.toml").string();
  std::ofstream(full_scene) << block;
  std::ofstream(reduced_scene) << block << "[reduction]\nmodes = 10\n";
  const SimulateRun full = simulate(dir, full_scene, "full", "--nset ZMIN");
  const SimulateRun reduced = simulate(dir, reduced_scene, "reduced", "--nset ZMIN");
  ASSERT_EQ(reduced.header, "time_s,force_dyn,activation,ux,uy,uz,penetration_cm");
  EXPECT_NE(reduced.err.find("reduction: basis "), std::string::npos) << reduced.err;
  ASSERT_EQ(reduced.rows.size(), 11u);
  ASSERT_EQ(full.rows.size(), 11u);
  double deepest = 0.0, off = 0.0;
  for (std::size_t k = 0; k < reduced.rows.size(); ++k) {
    deepest = std::max(deepest, reduced.rows[k][6]);
    off = std::max(off, std::abs(reduced.rows[k][5] - full.rows[k][5]));
  }
  std::printf("[ reduced  ] block on a plane: deepest %.3g cm, bottom %.3g cm off the full model's\n", deepest, off);
  EXPECT_LT(deepest, 0.005);
  EXPECT_GT(-reduced.rows.back()[5], 0.025);  // it fell onto the plane (it would sag 0.60 cm freely)
  EXPECT_LT(off, 2e-4);                       // 0.4% of the gap it fell through
}

// a kinematic [joint] (scenes/biceps_flexion.toml: the elbow's angle prescribed,
// the tendons' anchors ride on the forearm) reduces: the motion follows the full model's
TEST(ReductionEdges, AReducedMuscleOnAKinematicJointFollowsTheFullModel) {
  const ScratchDir dir("reduction_kinematic_joint");
  const std::string reduced_path = reduced_scene(dir, "biceps_flexion.toml", "0.5", "modes = 10");
  const std::string full_path = (dir.path() / "full.toml").string();
  std::string text = read_text(reduced_path);
  std::ofstream(full_path) << text.substr(0, text.rfind("[reduction]"));
  const SimulateRun full = simulate(dir, full_path, "full", "");
  const SimulateRun reduced = simulate(dir, reduced_path, "reduced", "");
  EXPECT_NE(reduced.err.find("reduction: basis "), std::string::npos) << reduced.err;
  const auto [error, largest] = largest_nodal_error(reduced, full);
  std::printf("[ reduced  ] kinematic biceps: largest displacement %.3g cm, reduced off by %.3g cm\n", largest, error);
  EXPECT_GT(largest, 0.5);  // cm: the elbow moves it
  EXPECT_LT(error, 0.01 * largest);
}
