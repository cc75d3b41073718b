// `myofem modes` through the real command:
// - Rayleigh damping D = alpha M + beta K is proportional: every mode keeps
//   its undamped shape and has zeta = alpha / (2 omega) + beta omega / 2 exactly
//   (underdamped: damped frequency omega sqrt(1 - zeta^2); overdamped: a real
//   pair with product omega^2), so the damped columns must match that formula;
// - the frog sag (held only by tendons) has no rigid-body zero modes once the
//   tendons are in the linearisation (about the static sag or a simulated
//   state), and --spectrum summarises the damped spectrum;
// - bad flags exit 2 with one error line.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "run_command.hpp"

namespace fs = std::filesystem;
using myofem::testing::read_numeric_csv;
using myofem::testing::run_myofem;

namespace {

constexpr double alpha = 6.0;    // 1/s: overdamps the lowest bending modes
constexpr double beta = 0.015;   // s: overdamps the modes above ~20 Hz

class ModesCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::path(::testing::TempDir()) /
            ("modes_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(m_dir / name) << text;
    return (m_dir / name).string();
  }
  /// The paper's frog column held at one end, elastic only, Rayleigh damped.
  std::string rayleigh_scene() {
    return write("rayleigh.toml",
                 "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 6.0]\ndivisions = [1, 1, 4]\n"
                 "[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.49\ndensity = 1.04\n"
                 "[damping]\nmass = " + std::to_string(alpha) + "\nstiffness = " + std::to_string(beta) +
                     "\n[[fixed]]\nnset = \"ZMIN\"\n");
  }
  void expect_one_line_error(const std::string& args, const std::string& words) {
    const auto r = run_myofem("modes " + args, m_dir.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  fs::path m_dir;
};

}  // namespace

TEST_F(ModesCommand, RayleighDampingRatioIsAlphaOverTwoOmegaPlusBetaOmegaOverTwo) {
  const std::string csv = (m_dir / "modes.csv").string();
  // every mode of the 144 free DOFs but one (the count stays below the DOFs)
  const auto r = run_myofem("modes '" + rayleigh_scene() + "' --count 143 --damped --csv '" + csv + "'", m_dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = read_numeric_csv(csv, header);
  ASSERT_EQ(header, "mode,frequency_hz,natural_hz,damped_hz,damping_ratio");
  ASSERT_EQ(rows.size(), 143u);
  int low_overdamped = 0, high_overdamped = 0, underdamped = 0;
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 5u);
    const double omega = 2.0 * M_PI * row[1];
    const double zeta = alpha / (2.0 * omega) + beta * omega / 2.0;
    EXPECT_NEAR(row[4], zeta, 1e-7 * zeta) << "mode " << row[0];
    EXPECT_NEAR(row[2], row[1], 1e-7 * row[1]) << "mode " << row[0] << ": natural frequency = undamped";
    const double damped_hz = zeta < 1.0 ? row[1] * std::sqrt(1.0 - zeta * zeta) : 0.0;
    EXPECT_NEAR(row[3], damped_hz, 1e-6 * row[1]) << "mode " << row[0];
    (zeta < 1.0 ? underdamped : omega < 10.0 ? low_overdamped : high_overdamped) += 1;
  }
  // both ends overdamped (real root pairs, among them modes of equal frequency), the middle ringing
  EXPECT_GT(low_overdamped, 1);
  EXPECT_GT(high_overdamped, 10);
  EXPECT_GT(underdamped, 10);
}

TEST_F(ModesCommand, UndampedColumnsKeepTheirMeaning) {
  // --elastic and the default agree on an elastic-only scene, and the plain CSV keeps two columns
  const std::string scene = rayleigh_scene();
  const std::string a = (m_dir / "a.csv").string(), b = (m_dir / "b.csv").string();
  ASSERT_EQ(run_myofem("modes '" + scene + "' --count 5 --csv '" + a + "'", m_dir.string()).exit_code, 0);
  ASSERT_EQ(run_myofem("modes '" + scene + "' --count 5 --elastic --csv '" + b + "'", m_dir.string()).exit_code, 0);
  std::string ha, hb;
  const auto ra = read_numeric_csv(a, ha), rb = read_numeric_csv(b, hb);
  EXPECT_EQ(ha, "mode,frequency_hz");
  EXPECT_EQ(hb, "mode,frequency_hz");
  ASSERT_EQ(ra.size(), 5u);
  ASSERT_EQ(rb.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(ra[i][1], rb[i][1], 1e-9 * rb[i][1]) << i;
}

TEST_F(ModesCommand, FrogSagHasNoRigidModesAndASpectrum) {
  const std::string scene = std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_sag.toml";
  const std::string csv = (m_dir / "frog.csv").string();
  // about the static sag, and about the simulated state at 1.4 s (still settling)
  const auto at_time = run_myofem("modes '" + scene + "' --count 8 --damped --time 1.4", m_dir.string());
  ASSERT_EQ(at_time.exit_code, 0) << at_time.err;
  EXPECT_NE(at_time.out.find("state at t = 1.4 s"), std::string::npos) << at_time.out;
  const auto r = run_myofem("modes '" + scene + "' --count 8 --spectrum --csv '" + csv + "'", m_dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = read_numeric_csv(csv, header);
  ASSERT_EQ(rows.size(), 8u);
  // the free body alone has six zero modes; the tendons hold every motion
  const auto elastic = run_myofem("modes '" + scene + "' --count 8 --elastic --csv '" + csv + "'", m_dir.string());
  ASSERT_EQ(elastic.exit_code, 0) << elastic.err;
  const auto free_rows = read_numeric_csv(csv, header);
  ASSERT_EQ(free_rows.size(), 8u);
  for (int i = 0; i < 6; ++i) EXPECT_LT(free_rows[i][1], 1e-3 * free_rows[6][1]) << "free body, mode " << i + 1;
  EXPECT_GT(rows[0][1], 0.05 * free_rows[6][1]) << "the tendons hold the body: no zero mode";
  for (const auto& row : rows) {
    EXPECT_TRUE(std::isfinite(row[4])) << "mode " << row[0];
    EXPECT_GT(row[4], 0.0) << "mode " << row[0] << ": Rayleigh and force-velocity damping are dissipative";
  }
  EXPECT_NE(r.out.find("# spectrum of the damped problem"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("lightly damped"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("tendons"), std::string::npos) << "the header names what is linearised\n" << r.out;
}

// A muscle nothing holds, under gravity, has no static equilibrium: its modes
// are taken about the rest state, where relaxed fibers at their optimal
// length add no stiffness (f_PE and its slope vanish at l = l0, a = 0), so
// the undamped frequencies are the free elastic body's, six zeros included.
TEST_F(ModesCommand, FreeMuscleUnderGravityFallsBackToTheRestState) {
  const std::string scene =
      write("free_muscle.toml",
            "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 6.0]\ndivisions = [1, 1, 4]\n"
            "[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.49\ndensity = 1.04\n"
            "[gravity]\nacceleration = [0.0, -980.0, 0.0]\n"
            "[muscle]\nmax_isometric_force = 2.77e5\nmax_shortening_velocity = 1.0\n"
            "activation = [[0.0, 0.0], [1.0, 0.0]]\n");
  const std::string csv = (m_dir / "free.csv").string(), elastic_csv = (m_dir / "elastic.csv").string();
  const auto r = run_myofem("modes '" + scene + "' --count 9 --csv '" + csv + "'", m_dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("mode frequency_hz\n", 0), 0u) << "the plain listing opens with the contract's header\n" << r.out;
  EXPECT_NE(r.err.find("rest state"), std::string::npos) << r.err;
  const auto e = run_myofem("modes '" + scene + "' --count 9 --elastic --csv '" + elastic_csv + "'", m_dir.string());
  ASSERT_EQ(e.exit_code, 0) << e.err;
  std::string header;
  const auto rows = read_numeric_csv(csv, header);
  const auto elastic_rows = read_numeric_csv(elastic_csv, header);
  ASSERT_EQ(rows.size(), 9u);
  ASSERT_EQ(elastic_rows.size(), 9u);
  for (int i = 0; i < 6; ++i) EXPECT_LT(rows[i][1], 1e-3 * elastic_rows[6][1]) << "rigid mode " << i + 1;
  for (int i = 6; i < 9; ++i) EXPECT_NEAR(rows[i][1], elastic_rows[i][1], 1e-9 * elastic_rows[i][1]) << "mode " << i + 1;
}

TEST_F(ModesCommand, BadFlagsExitTwoWithOneLine) {
  const std::string scene = "'" + rayleigh_scene() + "'";
  expect_one_line_error(scene + " --frobnicate", "frobnicate");
  expect_one_line_error(scene + " --count -3", "--count");
  expect_one_line_error(scene + " --count 0", "--count");
  expect_one_line_error(scene + " --count 100000", "free DOFs");
  expect_one_line_error(scene + " --activation 1.5", "--activation");
  expect_one_line_error(scene + " --activation 0.5", "no [muscle]");
}
