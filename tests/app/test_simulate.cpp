// `myofem simulate` through the real command: one row per output interval with
// the muscle force, activation and a node set's mean displacement (the scene
// as written: its [quick_release] protocol belongs to the experiment); a failing
// integration exits 1 with the simulated time and the cause and keeps the
// rows computed so far; our reduced sparse Newton solver and CVODE's own dense
// solver give the same trajectory (their counters and times are printed).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.hpp"

using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

constexpr double f0 = 2.77e5;  // dyne

std::string frog_scene(const std::string& extra_simulation_keys, const std::string& duration = "1.0") {
  std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_quick_release.toml");
  const std::string marker = "duration = 1.0";
  text.replace(text.find(marker), marker.size(), "duration = " + duration + "\n" + extra_simulation_keys);
  return text;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}


}  // namespace

// [simulation] max_newton_iterations reaches CVODE (CVodeSetMaxNonlinIters):
// allowed two Newton iterations a step instead of CVODE's three, the same
// clip's steps fail to converge more often, and allowed five, less often
// (measured 10, 7 and 3 failures)
TEST(Simulate, MaxNewtonIterationsReachesCvode) {
  const auto counters = [](const std::string& name, const std::string& keys) {
    const std::string scene = write(name + ".toml", frog_scene(keys, "0.35"));
    const std::string csv = ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_" + name + ".csv";
    const auto r = run_myofem("simulate '" + scene + "' --csv '" + csv + "' --stats", ::testing::TempDir());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto number_after = [&](const std::string& words) {
      const auto at = r.err.find(words);
      EXPECT_NE(at, std::string::npos) << r.err;
      return at == std::string::npos ? -1L : std::stol(r.err.substr(at + words.size()));
    };
    std::printf("[ newton   ] %s: %s", name.c_str(), r.err.c_str());
    return std::pair{number_after("newton iterations "), number_after("convergence failures ")};
  };
  const long failures_3 = counters("newton_default", "").second;
  const long failures_2 = counters("newton_2", "max_newton_iterations = 2\n").second;
  const long failures_5 = counters("newton_5", "max_newton_iterations = 5\n").second;
  EXPECT_GT(failures_2, failures_3);
  EXPECT_GT(failures_3, failures_5);
  const std::string bad = write("newton_0.toml", frog_scene("max_newton_iterations = 0\n", "0.35"));
  const auto r = run_myofem("simulate '" + bad + "' --csv '" + ::testing::TempDir() + "/newton_0.csv'", ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(bad + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[simulation] max_newton_iterations: must be >= 1"), std::string::npos) << r.err;
}

TEST(Simulate, WritesForceActivationAndNodeSetDisplacement) {
  const std::string scene = write("simulate.toml", frog_scene("", "0.35"));
  const std::string csv = ::testing::TempDir() + "/simulate_" + std::to_string(::getpid()) + ".csv";
  const auto r = run_myofem("simulate '" + scene + "' --csv '" + csv + "' --nset ZMAX --stats", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("steps"), std::string::npos);  // --stats
  std::string header;
  const auto rows = myofem::testing::read_numeric_csv(csv, header);
  EXPECT_EQ(header, "time_s,force_dyn,activation,ux,uy,uz");
  ASSERT_EQ(rows.size(), 351u);  // 0 .. 0.35 s every 1 ms
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(rows[i][0], 0.001 * i, 1e-12);
    EXPECT_NEAR(rows[i][2], std::min(1.0, rows[i][0] / 0.02), 1e-12);  // the scene's ramp
  }
  // simulate runs the scene as written: isometric (the release is the experiment's)
  EXPECT_NEAR(rows[290][1], f0, 0.01 * f0);
  EXPECT_LT(rows.back()[5], -0.005);  // the clamp end moved toward the bone (-z) as the tendons stretched
  EXPECT_LT(std::abs(rows.back()[3]) + std::abs(rows.back()[4]), 1e-9);  // and stayed on the axis
}

TEST(Simulate, FailureExitsOneWithTimeAndCauseAndKeepsRows) {
  const std::string scene = write("diverge.toml", frog_scene("max_num_steps = 40"));
  const std::string csv = ::testing::TempDir() + "/diverge_" + std::to_string(::getpid()) + ".csv";
  std::filesystem::remove(csv);
  const auto r = run_myofem("simulate '" + scene + "' --csv '" + csv + "'", ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  std::string header;
  const auto rows = myofem::testing::read_numeric_csv(csv, header);  // whole rows up to the failure
  EXPECT_EQ(header, "time_s,force_dyn,activation");
  ASSERT_GE(rows.size(), 1u);
  EXPECT_EQ(rows.front()[0], 0.0);
}

TEST(Simulate, ReducedSolverMatchesCvodesDenseSolver) {
  std::vector<std::vector<double>> results[2];
  const char* solvers[2] = {"reduced", "dense"};
  double seconds[2];
  for (int i = 0; i < 2; ++i) {
    const std::string scene =
        write(std::string("solver_") + solvers[i] + ".toml", frog_scene(std::string("linear_solver = \"") + solvers[i] + "\"", "0.4"));
    const std::string csv = ::testing::TempDir() + "/solver_" + solvers[i] + "_" + std::to_string(::getpid()) + ".csv";
    const auto start = std::chrono::steady_clock::now();
    const auto r = run_myofem("simulate '" + scene + "' --csv '" + csv + "' --nset ZMAX --stats", ::testing::TempDir());
    seconds[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::printf("%s: %.3f s wall; %s", solvers[i], seconds[i], r.err.c_str());
    std::string header;
    results[i] = myofem::testing::read_numeric_csv(csv, header);
  }
  std::printf("dense / reduced wall time: %.2f\n", seconds[1] / seconds[0]);
  ASSERT_EQ(results[0].size(), results[1].size());
  double force_error = 0.0, displacement_error = 0.0;
  for (std::size_t k = 0; k < results[0].size(); ++k) {
    force_error = std::max(force_error, std::abs(results[0][k][1] - results[1][k][1]));
    displacement_error = std::max(displacement_error, std::abs(results[0][k][5] - results[1][k][5]));
  }
  std::printf("largest difference: force %.3g dyne (%.2g F0), clamp-end displacement %.3g cm\n", force_error,
              force_error / f0, displacement_error);
  // both at rtol 1e-6: agreement to well within the integration error of the release
  EXPECT_LT(force_error, 2e-3 * f0);
  EXPECT_LT(displacement_error, 1e-3);
}

// --displacements: every node's displacement at the rows of --csv; the mean over
// a node set equals --nset's columns, the bone-end corners (held by stiff
// tendons) move least, and the scene's KLU solver gives the same nodal trajectory
TEST(Simulate, DisplacementsWriteEveryNodePerRow) {
  std::vector<std::vector<double>> nodal[2];
  std::vector<std::vector<double>> means;
  const char* solvers[2] = {"reduced", "klu"};
  for (int i = 0; i < 2; ++i) {
    const std::string scene = write(std::string("nodal_") + solvers[i] + ".toml",
                                    frog_scene(std::string("linear_solver = \"") + solvers[i] + "\"", "0.35"));
    const std::string csv = ::testing::TempDir() + "/nodal_" + solvers[i] + "_" + std::to_string(::getpid()) + ".csv";
    const std::string all = ::testing::TempDir() + "/nodal_" + solvers[i] + "_u_" + std::to_string(::getpid()) + ".csv";
    const auto r = run_myofem("simulate '" + scene + "' --csv '" + csv + "' --nset ALL --displacements '" + all + "'",
                              ::testing::TempDir());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string header;
    nodal[i] = myofem::testing::read_numeric_csv(all, header);
    EXPECT_EQ(header.rfind("time_s,ux_1,uy_1,uz_1,ux_2,", 0), 0u) << header.substr(0, 80);
    EXPECT_EQ(std::count(header.begin(), header.end(), ','), 3 * 56);  // the frog mesh: 56 nodes
    if (i == 0) means = myofem::testing::read_numeric_csv(csv, header);
  }
  ASSERT_EQ(nodal[0].size(), means.size());
  ASSERT_EQ(nodal[0].size(), 351u);
  double largest = 0.0, klu_difference = 0.0;
  for (std::size_t k = 0; k < means.size(); ++k) {
    ASSERT_EQ(nodal[0][k].size(), 1u + 3 * 56);
    EXPECT_EQ(nodal[0][k][0], means[k][0]);
    for (int d = 0; d < 3; ++d) {
      double mean = 0.0;
      for (int n = 0; n < 56; ++n) mean += nodal[0][k][1 + 3 * n + d] / 56.0;
      EXPECT_NEAR(mean, means[k][3 + d], 1e-9 + 1e-9 * std::abs(mean));
    }
    for (std::size_t j = 1; j < nodal[0][k].size(); ++j) {
      largest = std::max(largest, std::abs(nodal[0][k][j]));
      klu_difference = std::max(klu_difference, std::abs(nodal[0][k][j] - nodal[1][k][j]));
    }
  }
  EXPECT_GT(largest, 1e-3);  // the clamp end moved
  std::printf("largest nodal displacement %.4g cm; reduced vs klu: %.3g cm\n", largest, klu_difference);
  EXPECT_LT(klu_difference, 1e-4 * largest);  // both at rtol 1e-6
}

namespace {
long stat_count(const std::string& stats, const std::string& name) {
  const auto at = stats.find(name + " ");
  return at == std::string::npos ? -1 : std::stol(stats.substr(at + name.size() + 1));
}
}  // namespace

// [simulation] max_order reaches CVODE: BDF2 needs several times BDF5's steps
// for the same tolerance on the release, and lands on the same forces
TEST(Simulate, MaxOrderCapsTheBdfOrder) {
  std::vector<std::vector<double>> rows[2];
  long steps[2];
  const char* keys[2] = {"", "max_order = 2"};
  for (int i = 0; i < 2; ++i) {
    const std::string scene = write("order_" + std::to_string(i) + ".toml", frog_scene(keys[i], "0.35"));
    const std::string csv = ::testing::TempDir() + "/order_" + std::to_string(i) + "_" + std::to_string(::getpid()) + ".csv";
    const auto r = run_myofem("simulate '" + scene + "' --csv '" + csv + "' --stats", ::testing::TempDir());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    steps[i] = stat_count(r.err, "steps");
    std::string header;
    rows[i] = myofem::testing::read_numeric_csv(csv, header);
  }
  std::printf("steps: default order %ld, max_order 2 %ld\n", steps[0], steps[1]);
  EXPECT_GT(steps[1], 2 * steps[0]);
  ASSERT_EQ(rows[0].size(), rows[1].size());
  for (std::size_t k = 0; k < rows[0].size(); ++k) EXPECT_NEAR(rows[0][k][1], rows[1][k][1], 2e-3 * f0) << k;
}

// stability_limit_detection reaches CVODE: the frog clip at loose tolerances,
// where BDF's high orders meet its lightly damped modes, has orders cut (none
// without it)
TEST(Simulate, StabilityLimitDetectionCutsOrders) {
  std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_sag.toml");
  text.replace(text.find("rtol = 1e-5"), 11, "rtol = 1e-2");
  // (atol_velocity 0.1 took too much work with the detection once the tendons
  // damped themselves; 0.03 completes either way)
  text.replace(text.find("atol = 1e-6"), 11, "atol = 1e-3\natol_velocity = 0.03");
  for (auto at = text.find("../assets"); at != std::string::npos; at = text.find("../assets"))
    text.replace(at, 9, std::string(MYOFEM_SOURCE_DIR) + "/assets");
  long reductions[2];
  for (int on = 0; on < 2; ++on) {
    std::string variant = text;
    if (on) variant.replace(variant.find("rtol = 1e-2"), 11, "rtol = 1e-2\nstability_limit_detection = true");
    const std::string scene = write("stald_" + std::to_string(on) + ".toml", variant);
    const std::string csv = ::testing::TempDir() + "/stald_" + std::to_string(on) + "_" + std::to_string(::getpid()) + ".csv";
    const auto r = run_myofem("simulate '" + scene + "' --csv '" + csv + "' --stats", ::testing::TempDir());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    reductions[on] = stat_count(r.err, "stability order reductions");
    std::printf("%s", r.err.c_str());
  }
  EXPECT_EQ(reductions[0], -1) << "no counter without the detection";
  EXPECT_GT(reductions[1], 0);
}
