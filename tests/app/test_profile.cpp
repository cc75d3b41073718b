// `--profile` through the real command, and what it shows: each command
// computes only what its scene needs. No GL context, surface embedding or
// arrows unless frames are drawn, arrows only when shown; statics without
// CVODE where a scene asks for equilibria; outputs by dense interpolation
// (the steps do not depend on the output interval); the Newton matrix
// factorised once per CVODE setup and kept over steps; K and M assembled once.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "run_command.hpp"

using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

/// This run's folder: other checkouts run this suite in the same TempDir.
std::string make_scratch() {
  const std::string dir = ::testing::TempDir() + "/profile_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  return dir;
}

const std::string scratch = make_scratch();

// "profile: <section> <count> <seconds>" lines, by section
std::map<std::string, long> profile_counts(const std::string& err) {
  std::map<std::string, long> counts;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("profile: ", 0) != 0 || line == "profile: section count seconds") continue;
    std::istringstream fields(line.substr(9));
    std::string name, seconds;
    long count = -1;
    fields >> name >> count >> seconds;
    EXPECT_GE(count, 0) << line;
    counts[name] = count;
  }
  return counts;
}

long count_of(const std::map<std::string, long>& counts, const std::string& name) {
  const auto it = counts.find(name);
  return it == counts.end() ? 0 : it->second;
}

// frog_sag with its assets found from the temp dir and `replacements` applied
std::string frog_sag(const std::string& name, const std::map<std::string, std::string>& replacements) {
  std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_sag.toml");
  std::map<std::string, std::string> all = replacements;
  all["\"../assets/"] = "\"" + std::string(MYOFEM_SOURCE_DIR) + "/assets/";
  for (const auto& [from, to] : all) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  }
  const std::string path = scratch + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(Profile, OffByDefault) {
  const std::string scene = frog_sag("profile_off.toml", {{"duration = 3.0", "duration = 0.05"}});
  const auto r = run_myofem("simulate '" + scene + "' --csv '" + scratch + "/profile_off.csv'", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("profile:"), std::string::npos) << r.err;
}

TEST(Profile, SimulateDrawsNothingAssemblesOnceAndReusesFactorisations) {
  const std::string scene = frog_sag("profile_simulate.toml", {{"duration = 3.0", "duration = 0.3"}});
  const auto r = run_myofem("simulate '" + scene + "' --csv '" + scratch + "/profile_simulate.csv' --profile", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto counts = profile_counts(r.err);
  for (const char* section : {"render.gl_context", "render.embedding", "render.deform", "render.arrows", "render.draw",
                              "render.png_encode"})
    EXPECT_EQ(count_of(counts, section), 0) << section << "\n" << r.err;
  EXPECT_EQ(count_of(counts, "solve.integrate"), 1) << r.err;
  // linear material: the pattern built once, K and M (consistent) and C assembled once, never per Jacobian
  EXPECT_EQ(count_of(counts, "assembly.pattern"), 1) << r.err;
  EXPECT_EQ(count_of(counts, "assembly.stiffness"), 1) << r.err;
  EXPECT_EQ(count_of(counts, "assembly.mass"), 1) << r.err;
  EXPECT_EQ(count_of(counts, "assembly.lumped_mass"), 0) << r.err;
  EXPECT_EQ(count_of(counts, "assembly.damping"), 1) << r.err;
  // one factorisation per CVODE setup, kept over many steps and Jacobians over setups
  const long steps = count_of(counts, "cvode.steps");
  EXPECT_GT(steps, 50) << r.err;
  EXPECT_EQ(count_of(counts, "cvode.factorizations"), count_of(counts, "cvode.linear_setups")) << r.err;
  EXPECT_EQ(count_of(counts, "solve.factorization"), count_of(counts, "cvode.factorizations")) << r.err;
  EXPECT_LT(4 * count_of(counts, "cvode.factorizations"), steps) << r.err;
  EXPECT_LT(count_of(counts, "solve.jacobian"), count_of(counts, "cvode.factorizations")) << r.err;
  EXPECT_EQ(count_of(counts, "solve.force"), count_of(counts, "cvode.rhs_evals")) << r.err;
  // the steps by BDF's order: all of them, at orders 1-5, and more than one order
  long by_order = 0;
  int orders = 0;
  for (int order = 1; order <= 12; ++order) {
    const long n = count_of(counts, "cvode.steps_at_order_" + std::to_string(order));
    if (order > 5) {
      EXPECT_EQ(n, 0) << r.err;
    }
    by_order += n;
    orders += n > 0;
  }
  EXPECT_EQ(by_order, steps) << r.err;
  EXPECT_GE(orders, 3) << r.err;
}

TEST(Profile, InfoChecksTheElementsButAssemblesNothing) {
  const std::string scene = frog_sag("profile_info.toml", {});
  const auto r = run_myofem("info '" + scene + "' --profile", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"free_dofs\": 168"), std::string::npos) << r.out;
  const auto counts = profile_counts(r.err);
  EXPECT_EQ(count_of(counts, "scene.build_model"), 1) << r.err;
  // every element's Jacobian is checked (what rejects an inverted element) ...
  EXPECT_EQ(count_of(counts, "assembly.shapes"), 1) << r.err;
  // ... but no matrix is built: info prints counts and the mass, not K or M
  for (const char* section : {"assembly.pattern", "assembly.stiffness", "assembly.mass", "assembly.lumped_mass",
                              "assembly.damping", "assembly.loads"})
    EXPECT_EQ(count_of(counts, section), 0) << section << "\n" << r.err;
}

TEST(Profile, LumpedMassSkipsTheConsistentMass) {
  const std::string scene =
      frog_sag("profile_lumped.toml", {{"duration = 3.0", "duration = 0.01"}, {"[simulation]", "[simulation]\nmass_matrix = \"lumped\""}});
  const auto r = run_myofem("simulate '" + scene + "' --csv '" + scratch + "/profile_lumped.csv' --profile", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto counts = profile_counts(r.err);
  EXPECT_EQ(count_of(counts, "assembly.lumped_mass"), 1) << r.err;
  EXPECT_EQ(count_of(counts, "assembly.mass"), 0) << r.err;
  EXPECT_EQ(count_of(counts, "assembly.stiffness"), 1) << r.err;
}

TEST(Profile, OutputsComeFromDenseOutputNotFromSteps) {
  // an output interval 27x finer (and not commensurate) takes the very same steps
  const std::string coarse = frog_sag("profile_coarse.toml", {{"duration = 3.0", "duration = 0.3"}});
  const std::string fine = frog_sag("profile_fine.toml", {{"duration = 3.0", "duration = 0.3"},
                                                          {"output_interval = 0.01", "output_interval = 0.00037"}});
  const auto a = run_myofem("simulate '" + coarse + "' --csv '" + scratch + "/profile_coarse.csv' --profile", scratch);
  const auto b = run_myofem("simulate '" + fine + "' --csv '" + scratch + "/profile_fine.csv' --profile", scratch);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto ca = profile_counts(a.err), cb = profile_counts(b.err);
  EXPECT_GT(count_of(ca, "cvode.steps"), 0);
  EXPECT_EQ(count_of(ca, "cvode.steps"), count_of(cb, "cvode.steps"));
  EXPECT_EQ(count_of(ca, "cvode.rhs_evals"), count_of(cb, "cvode.rhs_evals"));
  std::string header;
  EXPECT_EQ(myofem::testing::read_numeric_csv(scratch + "/profile_coarse.csv", header).size(), 31u);
  EXPECT_EQ(myofem::testing::read_numeric_csv(scratch + "/profile_fine.csv", header).size(), 812u);
}

TEST(Profile, EquilibriaRunNoDynamicsAndNoRendering) {
  const std::string tension_length = std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_tension_length.toml";
  const auto r = run_myofem("experiment tension-length '" + tension_length + "' --csv '" + scratch +
                                "/profile_tl.csv' --lengths 3 --profile",
                            scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto counts = profile_counts(r.err);
  EXPECT_GT(count_of(counts, "statics.newton"), 0) << r.err;
  for (const char* section : {"cvode.steps", "solve.integrate", "solve.rhs", "render.gl_context", "render.embedding"})
    EXPECT_EQ(count_of(counts, section), 0) << section << "\n" << r.err;

  const std::string sag = frog_sag("profile_static.toml", {});
  const std::string frog_static = std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_static.toml";
  for (const std::string& command : {"static '" + frog_static + "'", "info '" + sag + "'", "modes '" + std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_static.toml' --count 3"}) {
    const auto s = run_myofem(command + " --profile", scratch);
    ASSERT_EQ(s.exit_code, 0) << command << "\n" << s.err;
    const auto c = profile_counts(s.err);
    EXPECT_EQ(count_of(c, "command"), 1) << command << "\n" << s.err;
    for (const char* section : {"cvode.steps", "solve.rhs", "render.gl_context", "render.embedding", "render.arrows"})
      EXPECT_EQ(count_of(c, section), 0) << command << ": " << section << "\n" << s.err;
  }
}

TEST(Profile, RenderEmbedsOnceAndComputesArrowsOnlyWhenShown) {
  for (const bool arrows : {true, false}) {
    // a [camera] and no overlay: each frame is drawn as soon as it is simulated
    const std::string scene = frog_sag(arrows ? "profile_arrows.toml" : "profile_no_arrows.toml",
                                       {{"arrows = true", arrows ? "arrows = true" : "arrows = false"},
                                        {"overlay = true", "overlay = false"},
                                        {"\n[render]\n", "\n[camera]\neye = [13.0, 2.5, 3.0]\ntarget = [0.0, -0.4, 3.0]\n[render]\n"}});
    const std::string dir = scratch + (arrows ? "/profile_arrows" : "/profile_no_arrows");
    const auto r = run_myofem("render '" + scene + "' -o '" + dir + "' --frames 0:3 --size 64x36 --profile", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto counts = profile_counts(r.err);
    EXPECT_EQ(count_of(counts, "render.gl_context"), 1) << r.err;
    EXPECT_EQ(count_of(counts, "render.embedding"), 1) << r.err;
    EXPECT_EQ(count_of(counts, "render.draw"), 3) << r.err;
    EXPECT_EQ(count_of(counts, "render.deform"), 3) << r.err;
    EXPECT_EQ(count_of(counts, "render.png_encode"), 3) << r.err;
    EXPECT_EQ(count_of(counts, "render.arrows"), arrows ? 3 : 0) << r.err;
    // simulated on its own thread: three frames and the end handed over, each one pushed once
    EXPECT_EQ(count_of(counts, "render.startup"), 1) << r.err;
    EXPECT_EQ(count_of(counts, "render.sim_wait"), 4) << r.err;
    EXPECT_EQ(count_of(counts, "solve.output_wait"), 3) << r.err;
    EXPECT_EQ(count_of(counts, "solve.sample_state"), 3) << r.err;
  }
}

TEST(Profile, ARenderFramedFromTheClipSimulatesItWholeFirst) {
  // no [camera]: the view frames the muscle over the whole clip, so all of it is simulated before frame 0
  const std::string scene = frog_sag("profile_framed.toml", {{"duration = 3.0", "duration = 0.5"}});
  const auto r = run_myofem("render '" + scene + "' -o '" + scratch + "/profile_framed' --frames 0:3 --size 64x36 --profile",
                            scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto counts = profile_counts(r.err);
  EXPECT_EQ(count_of(counts, "solve.sample_state"), 16) << r.err;  // 0 .. 0.5 s at 30 fps
  EXPECT_EQ(count_of(counts, "render.draw"), 3) << r.err;
  EXPECT_EQ(count_of(counts, "render.clip_look"), 1) << r.err;
}

TEST(Profile, ExportReadsTheCacheAndIntegratesNothing) {
  const std::string scene = frog_sag("profile_export.toml", {{"duration = 3.0", "duration = 0.1"}});
  const std::string cache = scratch + "/profile_export.cache";
  const auto simulated = run_myofem("simulate '" + scene + "' --cache '" + cache + "'", scratch);
  ASSERT_EQ(simulated.exit_code, 0) << simulated.err;
  const auto r = run_myofem("export '" + scene + "' --from-cache '" + cache + "' --obj '" + scratch +
                                "/profile_export.obj' --vtu '" + scratch + "/profile_export_vtu' --profile",
                            scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto counts = profile_counts(r.err);
  for (const char* section : {"command", "export.cache", "export.surfaces", "export.vtu"})
    EXPECT_EQ(count_of(counts, section), 1) << section << "\n" << r.err;
  // the clip comes from the cache: no step integrated, no operator assembled
  for (const char* section : {"cvode.steps", "solve.rhs", "assembly.stiffness", "assembly.mass"})
    EXPECT_EQ(count_of(counts, section), 0) << section << "\n" << r.err;
}
