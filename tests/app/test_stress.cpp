// Numerical stability stress tests (ctest label "stress"): `myofem simulate`
// through the real command over sweeps of Poisson's ratio, Young's modulus,
// tendon stiffness, instantaneous activation steps, Vmax, mesh refinement,
// tolerances, materials and methods, each under a wall-clock and a CPU-time
// limit (killed past either: a hang is a failure).
//
// Every run must either
//   - exit 0 with finite CSVs (no NaN or inf in the force or in any node's
//     displacement) and bounded motion: every node stays within
//     kDisplacementBound (3 rest lengths of the muscle) of its rest position, or
//   - exit 1 with one line "error: ... t = <simulated time> s: <cause>" and
//     finite rows up to the failure;
// never a signal, never bad-input exit 2, never past the time limit (killed).
// Each case prints a row "stress | case | outcome | steps | wall"; running the
// binary directly (all cases in one process) also prints the whole table.

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace {

constexpr double kRestLength = 6.0;                       // cm, the frog muscle
constexpr double kDisplacementBound = 3.0 * kRestLength;  // cm
// per run: killed past either limit (wall: a blocked hang; CPU: a spinning one,
// and robust to a loaded machine, where wall time runs 5-10x the CPU time)
// (MYOFEM_TEST_TIME_SCALE stretches both for a slower build: tools/run_tests.sh --sanitize)
constexpr int kWallLimitSeconds = 240;
constexpr int kCpuLimitSeconds = 60;

int time_scale() {
  const char* scale = std::getenv("MYOFEM_TEST_TIME_SCALE");
  return scale && std::atoi(scale) > 1 ? std::atoi(scale) : 1;
}

struct StressCase {
  std::string name;
  // key = value lines replacing or adding keys, by table: "[material] poisson_ratio = 0.499"
  std::vector<std::string> edits;
};

std::ostream& operator<<(std::ostream& out, const StressCase& c) { return out << c.name; }

// The frog muscle between its tendons, under gravity, activated at 0.1 s over
// 20 ms; short, so that a few dozen cases stay within the ctest budget.
std::string base_scene() {
  return R"([mesh]
generator = "box"
size = [1.0, 1.0, 6.0]
divisions = [1, 1, 4]
origin = [-0.5, -0.5, 0.0]

[material]
model = "linear"
youngs_modulus = 1000.0
poisson_ratio = 0.49
density = 1.04

[gravity]
acceleration = [0.0, -980.0, 0.0]

[damping]
mass = 2.0
stiffness = 3e-4

[muscle]
max_isometric_force = 2.77e5
max_shortening_velocity = 1.0
force_velocity = true
activation = [[0.0, 0.0], [0.1, 0.0], [0.12, 1.0]]

[[tendon]]
name = "bone"
nset = "ZMIN_CORNERS"
direction = [0.0, 0.0, -1.0]
rest_length = 0.5

[[tendon]]
name = "clamp"
nset = "ZMAX_CORNERS"
direction = [0.0, 0.0, 1.0]
rest_length = 0.5
measure = true

[simulation]
duration = 0.3
output_interval = 0.01
rtol = 1e-5
atol = 1e-6
)";
}

// Applies "[table] key = value" edits; a [[tendon]] edit applies to every tendon.
std::string edited_scene(const std::vector<std::string>& edits) {
  std::vector<std::string> lines;
  std::istringstream in(base_scene());
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (const std::string& edit : edits) {
    const auto close = edit.find("] ");
    const std::string header = edit.substr(0, close + 1);
    const std::string assignment = edit.substr(close + 2);
    const std::string key = assignment.substr(0, assignment.find(' '));
    bool applied = false;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (lines[i] != header) continue;
      std::size_t j = i + 1;
      bool replaced = false;
      for (; j < lines.size() && !lines[j].empty() && lines[j][0] != '['; ++j)
        if (lines[j].rfind(key + " =", 0) == 0) {
          lines[j] = assignment;
          replaced = true;
        }
      if (!replaced) lines.insert(lines.begin() + static_cast<long>(i) + 1, assignment);
      applied = true;
    }
    if (!applied) throw std::logic_error("no table " + header + " in the stress scene");
  }
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

struct Outcome {
  int exit_code = -1;  // 128 + signal when killed; 124 when past the time limit
  std::string err;
  double wall_s = 0.0;
  double cpu_s = 0.0;  // user + system of the child processes
  long steps = -1;
};

Outcome run_limited(const std::string& args, const std::string& stem) {
  const std::string err_file = stem + ".stderr";
  // coreutils timeout: SIGKILL past the wall limit (exit 137); ulimit -t: SIGKILL
  // past the CPU limit (exit 137 too)
  const std::string command = "ulimit -t " + std::to_string(kCpuLimitSeconds * time_scale()) + "; timeout -s KILL " +
                              std::to_string(kWallLimitSeconds * time_scale()) + " '" + MYOFEM_EXECUTABLE + "' " + args +
                              " >/dev/null 2>'" + err_file + "' </dev/null";
  rusage before{}, after{};
  getrusage(RUSAGE_CHILDREN, &before);
  const auto start = std::chrono::steady_clock::now();
  const int status = std::system(command.c_str());
  Outcome o;
  o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  getrusage(RUSAGE_CHILDREN, &after);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; };
  o.cpu_s = seconds(after.ru_utime) - seconds(before.ru_utime) + seconds(after.ru_stime) - seconds(before.ru_stime);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  o.err = myofem::testing::read_text(err_file);
  std::remove(err_file.c_str());
  std::smatch m;
  if (std::regex_search(o.err, m, std::regex("cvode: steps ([0-9]+)"))) o.steps = std::stol(m[1]);
  return o;
}

// All fields of a numeric CSV (header skipped); false when a field is not a finite number.
bool all_finite(const std::string& path, std::vector<std::vector<double>>& rows) {
  std::istringstream in(myofem::testing::read_text(path));
  std::string line;
  std::getline(in, line);
  for (; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) {
      char* end = nullptr;
      const double value = std::strtod(f.c_str(), &end);
      if (end == f.c_str() || *end != '\0' || !std::isfinite(value)) return false;
      row.push_back(value);
    }
    rows.push_back(row);
  }
  return true;
}

struct TableRow {
  std::string name, outcome;
  long steps;
  double wall_s, cpu_s;
};
std::vector<TableRow>& table() {
  static std::vector<TableRow> rows;
  return rows;
}

class Stress : public ::testing::TestWithParam<StressCase> {
 public:
  static void TearDownTestSuite() {
    if (table().size() < 2) return;
    std::printf("\nstress table (%zu cases)\n%-30s %-60s %7s %7s %7s\n", table().size(), "case", "outcome", "steps",
                "wall_s", "cpu_s");
    for (const auto& r : table())
      std::printf("%-30s %-60s %7ld %7.2f %7.2f\n", r.name.c_str(), r.outcome.c_str(), r.steps, r.wall_s, r.cpu_s);
  }
};

TEST_P(Stress, CompletesBoundedOrFailsCleanly) {
  const StressCase& c = GetParam();
  const std::string stem = ::testing::TempDir() + "/stress_" + c.name + "_" + std::to_string(::getpid());
  const std::string scene = stem + ".toml";
  const std::string csv = stem + ".csv";
  const std::string nodal = stem + "_u.csv";
  std::ofstream(scene) << edited_scene(c.edits);

  const Outcome o =
      run_limited("simulate '" + scene + "' --csv '" + csv + "' --displacements '" + nodal + "' --stats", stem);
  std::string outcome;
  if (o.exit_code == 0) {
    outcome = "completes";
  } else if (o.exit_code == 1) {
    const std::string first_line = o.err.substr(0, o.err.find('\n'));
    outcome = "exit 1: " + first_line.substr(0, 52);
  } else {
    outcome = "BAD: exit " + std::to_string(o.exit_code);
  }
  table().push_back({c.name, outcome, o.steps, o.wall_s, o.cpu_s});
  std::printf("stress | %s | %s | %ld steps | %.2f s wall | %.2f s cpu\n", c.name.c_str(), outcome.c_str(), o.steps,
              o.wall_s, o.cpu_s);

  ASSERT_TRUE(o.exit_code == 0 || o.exit_code == 1)
      << "exit " << o.exit_code << (o.exit_code == 137 ? " (killed: past the wall or CPU time limit)" : "") << "\n"
      << o.err;
  std::vector<std::vector<double>> force_rows, nodal_rows;
  EXPECT_TRUE(all_finite(csv, force_rows)) << "a non-finite value in " << csv;
  EXPECT_TRUE(all_finite(nodal, nodal_rows)) << "a non-finite value in " << nodal;
  EXPECT_EQ(force_rows.size(), nodal_rows.size());
  if (o.exit_code == 1) {
    // one clear line naming the simulated time and the cause
    EXPECT_EQ(o.err.rfind("error: ", 0), 0u) << o.err;
    EXPECT_TRUE(std::regex_search(o.err, std::regex("t = [-0-9.e+]+ s: \\S"))) << o.err;
    return;
  }
  ASSERT_GE(force_rows.size(), 31u);  // 0 .. 0.3 s every 10 ms
  double largest = 0.0;
  for (const auto& row : nodal_rows)
    for (std::size_t k = 1; k + 2 < row.size(); k += 3)
      largest = std::max(largest, std::sqrt(row[k] * row[k] + row[k + 1] * row[k + 1] + row[k + 2] * row[k + 2]));
  EXPECT_LT(largest, kDisplacementBound) << "a node moved " << largest << " cm";
}

std::vector<StressCase> cases() {
  std::vector<StressCase> list;
  for (const char* nu : {"0.3", "0.45", "0.49", "0.499"})
    list.push_back({std::string("poisson_") + nu, {std::string("[material] poisson_ratio = ") + nu}});
  for (const char* e : {"1e2", "1e4", "1e5", "1e6"})
    list.push_back({std::string("youngs_") + e, {std::string("[material] youngs_modulus = ") + e}});
  for (const char* f : {"1e3", "1e8"})
    list.push_back({std::string("tendon_max_force_") + f, {std::string("[[tendon]] max_force = ") + f}});
  list.push_back({"activation_step_at_0", {"[muscle] activation = [[0.0, 1.0]]"}});
  list.push_back({"activation_step_in_1e-7s", {"[muscle] activation = [[0.0, 0.0], [0.1, 0.0], [0.1000001, 1.0]]"}});
  list.push_back({"activation_step_no_fv",
                  {"[muscle] activation = [[0.0, 0.0], [0.1, 0.0], [0.1000001, 1.0]]", "[muscle] force_velocity = false"}});
  list.push_back({"activation_step_off_in_1e-7s",
                  {"[muscle] activation = [[0.0, 1.0], [0.15, 1.0], [0.1500001, 0.0]]"}});
  for (const char* v : {"0.1", "10", "100"})
    list.push_back({std::string("vmax_") + v, {std::string("[muscle] max_shortening_velocity = ") + v}});
  list.push_back({"mesh_1x1x8", {"[mesh] divisions = [1, 1, 8]"}});
  list.push_back({"mesh_2x2x4", {"[mesh] divisions = [2, 2, 4]"}});
  list.push_back({"mesh_2x2x8", {"[mesh] divisions = [2, 2, 8]"}});
  for (const char* r : {"1e-3", "1e-7", "1e-9"})
    list.push_back({std::string("rtol_") + r, {std::string("[simulation] rtol = ") + r,
                                               std::string("[simulation] atol = ") + r}});
  list.push_back({"corotational_E1e4", {"[material] model = \"corotational\"", "[material] youngs_modulus = 1e4"}});
  for (const char* m : {"corotational", "neo_hookean"})
    list.push_back({m, {std::string("[material] model = \"") + m + "\""}});
  list.push_back({"neo_hookean_nu0.499_E1e2",
                  {"[material] model = \"neo_hookean\"", "[material] poisson_ratio = 0.499",
                   "[material] youngs_modulus = 1e2"}});
  list.push_back({"corotational_step_vmax100",
                  {"[material] model = \"corotational\"", "[muscle] max_shortening_velocity = 100",
                   "[muscle] activation = [[0.0, 1.0]]"}});
  list.push_back({"linear_E1e6_nu0.499", {"[material] youngs_modulus = 1e6", "[material] poisson_ratio = 0.499"}});
  list.push_back({"no_damping_step", {"[damping] mass = 0.0", "[damping] stiffness = 0.0",
                                      "[muscle] activation = [[0.0, 1.0]]"}});
  // Adams on this stiff system: CVODE's step limit (a clean exit 1), kept short
  list.push_back({"adams", {"[simulation] method = \"adams\"", "[simulation] max_num_steps = 20000"}});
  list.push_back({"adams_soft_no_tendon_stiffness",
                  {"[simulation] method = \"adams\"", "[damping] stiffness = 0.0", "[simulation] duration = 0.05",
                   "[simulation] output_interval = 0.001"}});
  list.push_back({"klu", {"[simulation] linear_solver = \"klu\""}});
  list.push_back({"lumped_mass", {"[simulation] mass_matrix = \"lumped\""}});
  return list;
}

INSTANTIATE_TEST_SUITE_P(Sweeps, Stress, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<StressCase>& info) {
                           std::string name = info.param.name;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
