// Element and assembly validation against CalculiX (DESIGN.md, "Validation").
//
// Runs the myofem executable on the scenes in tests/data/ccx (made, with the
// reference CSVs, by tools/ccx_reference.py from ccx 2.20 runs on the same C3D20
// decks) and checks
//   - static: every node's ux, uy, uz within 1e-6 x the largest ccx |u|;
//   - modes: each of the lowest 8 frequencies within 1e-6 relative.
// Needs the compile definitions MYOFEM_EXECUTABLE and MYOFEM_TEST_DATA_DIR
// (string literals: path of the myofem executable, and of tests/data).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/wait.h>
#endif

#ifndef MYOFEM_EXECUTABLE
#error "define MYOFEM_EXECUTABLE as the path of the myofem executable (a string literal)"
#endif
#ifndef MYOFEM_TEST_DATA_DIR
#error "define MYOFEM_TEST_DATA_DIR as the path of tests/data (a string literal)"
#endif

namespace {

namespace fs = std::filesystem;

constexpr double kDisplacementTolerance = 1e-6;  // x max |u| of ccx
constexpr double kFrequencyTolerance = 1e-6;     // relative
constexpr int kModeCount = 8;

fs::path dataDir() { return fs::path(MYOFEM_TEST_DATA_DIR) / "ccx"; }

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCommas(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A CSV file as header + rows of numbers; `error` is set when it cannot be read.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::string error;
};

Csv readCsv(const fs::path& p) {
  Csv csv;
  std::ifstream in(p);
  if (!in) {
    csv.error = "cannot open " + p.string();
    return csv;
  }
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    line = trim(line);
    if (line.empty()) continue;
    const auto fields = splitCommas(line);
    if (csv.header.empty()) {
      csv.header = fields;
      continue;
    }
    if (fields.size() != csv.header.size()) {
      csv.error = p.string() + ":" + std::to_string(lineNo) + ": " +
                  std::to_string(fields.size()) + " fields, header has " +
                  std::to_string(csv.header.size());
      return csv;
    }
    std::vector<double> row;
    for (const auto& f : fields) {
      try {
        std::size_t used = 0;
        row.push_back(std::stod(f, &used));
        if (used != f.size()) throw std::invalid_argument(f);
      } catch (const std::exception&) {
        csv.error = p.string() + ":" + std::to_string(lineNo) + ": not a number: '" + f + "'";
        return csv;
      }
    }
    csv.rows.push_back(std::move(row));
  }
  if (csv.header.empty()) csv.error = p.string() + ": empty file";
  return csv;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
  return s;
}

// Node id -> reference coordinates from the *NODE block of a C3D20 .inp mesh.
std::map<long, std::array<double, 3>> readInpNodes(const fs::path& p) {
  std::map<long, std::array<double, 3>> nodes;
  std::ifstream in(p);
  std::string line;
  bool inNodes = false;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty() || line.rfind("**", 0) == 0) continue;
    if (line[0] == '*') {
      std::string key = line.substr(0, line.find(','));
      std::transform(key.begin(), key.end(), key.begin(),
                     [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
      inNodes = trim(key) == "*NODE";
      continue;
    }
    if (!inNodes) continue;
    const auto f = splitCommas(line);
    if (f.size() < 4) continue;
    nodes[std::stol(f[0])] = {std::stod(f[1]), std::stod(f[2]), std::stod(f[3])};
  }
  return nodes;
}

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}

// A fresh path in the test temp dir; removed (with its .err file) on destruction.
class TempFile {
 public:
  explicit TempFile(const std::string& stem) {
    static std::atomic<unsigned> counter{0};
    std::random_device rd;
    const auto tick = std::chrono::steady_clock::now().time_since_epoch().count();
    std::ostringstream name;
    name << "myofem_ccx_" << stem << "_" << std::hex << rd() << "_" << tick << "_"
         << counter++ << ".csv";
    path_ = fs::path(::testing::TempDir()) / name.str();
  }
  ~TempFile() {
    std::error_code ec;
    fs::remove(path_, ec);
    fs::remove(errPath(), ec);
  }
  const fs::path& path() const { return path_; }
  fs::path errPath() const { return fs::path(path_.string() + ".err"); }

 private:
  fs::path path_;
};

// Runs `myofem ARGS` with stderr captured; returns "" on exit 0, else a message.
std::string runMyofem(const std::vector<std::string>& args, const TempFile& out) {
  const fs::path exe(MYOFEM_EXECUTABLE);
  if (!fs::exists(exe)) return "myofem executable not found: " + exe.string();
  std::string cmd = shellQuote(exe.string());
  for (const auto& a : args) cmd += " " + shellQuote(a);
  cmd += " > /dev/null 2> " + shellQuote(out.errPath().string());
  const int status = std::system(cmd.c_str());
  int code = status;
#if defined(__unix__) || defined(__APPLE__)
  if (status != -1 && WIFEXITED(status)) code = WEXITSTATUS(status);
  else if (status != -1 && WIFSIGNALED(status))
    return "myofem was killed by signal " + std::to_string(WTERMSIG(status)) + ": " + cmd +
           "\nstderr:\n" + readFile(out.errPath());
#endif
  if (code != 0)
    return "myofem exited with status " + std::to_string(code) + ": " + cmd +
           "\nstderr:\n" + readFile(out.errPath());
  if (!fs::exists(out.path())) return "myofem wrote no CSV: " + cmd;
  return "";
}

class CcxAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(CcxAgreement, StaticDisplacementsMatchCalculix) {
  const std::string name = GetParam();
  const fs::path scene = dataDir() / (name + "_static.toml");
  ASSERT_TRUE(fs::exists(scene)) << "missing scene " << scene;

  const Csv ref = readCsv(dataDir() / (name + "_static.csv"));
  ASSERT_TRUE(ref.error.empty()) << ref.error;
  ASSERT_EQ(joined(ref.header), "node,ux,uy,uz");
  ASSERT_FALSE(ref.rows.empty());
  const auto coords = readInpNodes(dataDir() / (name + "_mesh.inp"));
  ASSERT_EQ(coords.size(), ref.rows.size()) << "reference CSV and mesh disagree on node count";

  TempFile out(name + "_static");
  const std::string err = runMyofem({"static", scene.string(), "--csv", out.path().string()}, out);
  ASSERT_TRUE(err.empty()) << err;

  const Csv got = readCsv(out.path());
  ASSERT_TRUE(got.error.empty()) << got.error;
  ASSERT_EQ(joined(got.header), "node,x,y,z,ux,uy,uz");

  std::map<long, const std::vector<double>*> byNode;
  for (const auto& row : got.rows) {
    const long id = std::lround(row[0]);
    ASSERT_TRUE(byNode.emplace(id, &row).second) << "node " << id << " appears twice";
  }
  EXPECT_EQ(byNode.size(), ref.rows.size()) << "myofem and ccx report different node counts";

  double umax = 0, extent = 0;
  for (const auto& r : ref.rows) umax = std::max(umax, std::hypot(r[1], r[2], r[3]));
  for (const auto& [id, x] : coords)
    for (double v : x) extent = std::max(extent, std::abs(v));
  ASSERT_GT(umax, 0.0);
  const double tol = kDisplacementTolerance * umax;
  const double coordTol = 1e-5 * extent;  // only checks that ids name the same nodes

  int failures = 0, coordFailures = 0;
  double worst = 0;
  std::ostringstream detail;
  detail.precision(12);
  const char* comp[] = {"ux", "uy", "uz"};
  for (const auto& r : ref.rows) {
    const long id = std::lround(r[0]);
    const auto it = byNode.find(id);
    if (it == byNode.end()) {
      ADD_FAILURE() << "node " << id << " missing from myofem's CSV";
      continue;
    }
    const auto& g = *it->second;
    const auto& x = coords.at(id);
    for (int d = 0; d < 3; ++d) {
      if (std::abs(g[1 + d] - x[d]) > coordTol && coordFailures++ < 5)
        ADD_FAILURE() << "node " << id << ": reference coordinate " << "xyz"[d] << " = "
                      << g[1 + d] << ", mesh file says " << x[d];
    }
    for (int d = 0; d < 3; ++d) {
      const double e = std::abs(g[4 + d] - r[1 + d]);
      worst = std::max(worst, e);
      if (e > tol && failures++ < 10)
        detail << "\n  node " << id << " " << comp[d] << ": myofem " << g[4 + d] << ", ccx "
               << r[1 + d] << ", diff " << e;
    }
  }
  EXPECT_EQ(failures, 0) << failures << " displacement components differ from ccx by more than "
                         << tol << " cm (1e-6 of max |u| = " << umax << " cm); worst "
                         << worst / umax << " of max |u|" << detail.str();
  RecordProperty("worst_relative_displacement_error", std::to_string(worst / umax));
}

TEST_P(CcxAgreement, NaturalFrequenciesMatchCalculix) {
  const std::string name = GetParam();
  const fs::path scene = dataDir() / (name + "_modes.toml");
  ASSERT_TRUE(fs::exists(scene)) << "missing scene " << scene;

  const Csv ref = readCsv(dataDir() / (name + "_modes.csv"));
  ASSERT_TRUE(ref.error.empty()) << ref.error;
  ASSERT_EQ(joined(ref.header), "mode,frequency_hz");
  ASSERT_GE(ref.rows.size(), static_cast<std::size_t>(kModeCount));

  TempFile out(name + "_modes");
  const std::string err = runMyofem(
      {"modes", scene.string(), "--count", std::to_string(kModeCount), "--csv", out.path().string()},
      out);
  ASSERT_TRUE(err.empty()) << err;

  const Csv got = readCsv(out.path());
  ASSERT_TRUE(got.error.empty()) << got.error;
  ASSERT_EQ(joined(got.header), "mode,frequency_hz");
  ASSERT_EQ(got.rows.size(), static_cast<std::size_t>(kModeCount));

  double worst = 0;
  for (int m = 0; m < kModeCount; ++m) {
    EXPECT_EQ(std::lround(got.rows[m][0]), m + 1) << "mode numbers must run 1.." << kModeCount;
    const double f = got.rows[m][1], fref = ref.rows[m][1];
    const double rel = std::abs(f - fref) / fref;
    worst = std::max(worst, rel);
    EXPECT_LE(rel, kFrequencyTolerance)
        << "mode " << m + 1 << ": myofem " << f << " Hz, ccx " << fref << " Hz";
  }
  RecordProperty("worst_relative_frequency_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(Meshes, CcxAgreement, ::testing::Values("block", "curved"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

}  // namespace
