// Bad input through the real command: every case exits 2 with exactly one
// line `error: <file>[:<line>]: <what>` on stderr, and leaves no output file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_command.hpp"

namespace fs = std::filesystem;
using myofem::testing::run_myofem;

namespace {

// natural coordinates of the C3D20 nodes, to write a unit-cube deck by hand
const int natural[20][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1}, {1, -1, 1}, {1, 1, 1},
                            {-1, 1, 1},   {0, -1, -1}, {1, 0, -1}, {0, 1, -1},  {-1, 0, -1}, {0, -1, 1}, {1, 0, 1},
                            {0, 1, 1},    {-1, 0, 1},  {-1, -1, 0}, {1, -1, 0}, {1, 1, 0},   {-1, 1, 0}};

/// One brick deck; `mirror` flips z so the element is inverted.
std::string cube_deck(bool mirror = false) {
  std::ostringstream s;
  s << "** one C3D20 brick\n*NODE\n";
  for (int i = 0; i < 20; ++i)
    s << i + 1 << ", " << 0.5 * (natural[i][0] + 1) << ", " << 0.5 * (natural[i][1] + 1) << ", "
      << (mirror ? -0.5 : 0.5) * (natural[i][2] + 1) << "\n";
  s << "*ELEMENT, TYPE=C3D20, ELSET=EALL\n1, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16,\n17, 18, 19, 20\n";
  s << "*NSET, NSET=BASE\n1, 2, 3, 4, 9, 10, 11, 12\n";
  return s.str();
}

std::string scene_text(const std::string& mesh_file) {
  return "[mesh]\nfile = \"" + mesh_file +
         "\"\n[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.49\ndensity = 1.04\n"
         "[gravity]\nacceleration = [0.0, 0.0, -980.0]\n[[fixed]]\nnset = \"BASE\"\n";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class CliErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::path(::testing::TempDir()) / ("cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
                                                  std::to_string(::getpid()));
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(m_dir / name) << text;
    return (m_dir / name).string();
  }
  /// Runs `static scene --csv out`, expects exit 2 and one error line naming `file` (and `:line` when > 0).
  void expect_input_error(const std::string& scene, const std::string& file, int line, const std::string& words) {
    const std::string csv = (m_dir / "out.csv").string();
    const auto r = run_myofem("static '" + scene + "' --csv '" + csv + "'", m_dir.string());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const std::string prefix = "error: " + file + (line > 0 ? ":" + std::to_string(line) : "") + ": ";
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << "stderr: " << r.err << "expected prefix: " << prefix;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(csv));
    for (const auto& entry : fs::directory_iterator(m_dir))
      EXPECT_EQ(entry.path().filename().string().find(".out.csv"), std::string::npos) << "temporary left behind";
  }
  fs::path m_dir;
};

}  // namespace

TEST_F(CliErrors, ValidDeckRuns) {
  write("cube.inp", cube_deck());
  const std::string scene = write("scene.toml", scene_text("cube.inp"));
  const auto r = run_myofem("static '" + scene + "' --csv '" + (m_dir / "ok.csv").string() + "'", m_dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(m_dir / "ok.csv"));
}

TEST_F(CliErrors, MissingSceneFile) {
  const std::string scene = (m_dir / "absent.toml").string();
  expect_input_error(scene, scene, 0, "cannot open");
}

TEST_F(CliErrors, MissingMeshFile) {
  const std::string scene = write("scene.toml", scene_text("absent.inp"));
  expect_input_error(scene, scene, 2, "absent.inp");
}

TEST_F(CliErrors, MalformedInpLine) {
  const std::string inp = write("cube.inp", replace(cube_deck(), "\n3, 1, 1, 0\n", "\n3, 1, 1x, 0\n"));
  expect_input_error(write("scene.toml", scene_text("cube.inp")), inp, 5, "1x");
}

TEST_F(CliErrors, WrongNodeCount) {
  const std::string inp = write("cube.inp", replace(cube_deck(), "17, 18, 19, 20\n", "17, 18, 19\n"));
  expect_input_error(write("scene.toml", scene_text("cube.inp")), inp, 24, "19");
}

TEST_F(CliErrors, UnknownNodeId) {
  const std::string inp = write("cube.inp", replace(cube_deck(), "17, 18, 19, 20\n", "17, 18, 19, 999\n"));
  expect_input_error(write("scene.toml", scene_text("cube.inp")), inp, 24, "999");
}

TEST_F(CliErrors, UnknownNodeSet) {
  write("cube.inp", cube_deck());
  const std::string scene = write("scene.toml", replace(scene_text("cube.inp"), "\"BASE\"", "\"TOP\""));
  expect_input_error(scene, scene, 11, "TOP");
}

TEST_F(CliErrors, NodeSetOfOnlyNodesNoElementUses) {
  // node 21 is in no element: it is dropped, and BASE has nothing left to hold
  const std::string deck = replace(replace(cube_deck(), "*ELEMENT", "21, 5.0, 5.0, 5.0\n*ELEMENT"),
                                   "*NSET, NSET=BASE\n1, 2, 3, 4, 9, 10, 11, 12\n", "*NSET, NSET=BASE\n21\n");
  write("cube.inp", deck);
  const std::string scene = write("scene.toml", scene_text("cube.inp"));
  expect_input_error(scene, scene, 11, "node set 'BASE' has no node of an element");
}

TEST_F(CliErrors, NodeThatNoElementUsesIsDropped) {
  write("cube.inp", replace(cube_deck(), "*ELEMENT", "21, 5.0, 5.0, 5.0\n*ELEMENT"));
  const std::string scene = write("scene.toml", scene_text("cube.inp"));
  const auto info = run_myofem("info '" + scene + "'", m_dir.string());
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("\"nodes\": 20,\n  \"unused_nodes\": 1,"), std::string::npos) << info.out;
  const auto r = run_myofem("static '" + scene + "' --csv '" + (m_dir / "ok.csv").string() + "'", m_dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(CliErrors, NonPositiveDensity) {
  write("cube.inp", cube_deck());
  const std::string scene = write("scene.toml", replace(scene_text("cube.inp"), "density = 1.04", "density = 0.0"));
  expect_input_error(scene, scene, 7, "density");
}

TEST_F(CliErrors, NonPositiveModulus) {
  write("cube.inp", cube_deck());
  const std::string scene = write("scene.toml", replace(scene_text("cube.inp"), "= 1000.0", "= -1000.0"));
  expect_input_error(scene, scene, 5, "youngs_modulus");
}

TEST_F(CliErrors, PoissonRatioAtHalf) {
  write("cube.inp", cube_deck());
  const std::string scene = write("scene.toml", replace(scene_text("cube.inp"), "= 0.49", "= 0.5"));
  expect_input_error(scene, scene, 6, "poisson_ratio");
}

TEST_F(CliErrors, NotANumber) {
  write("cube.inp", cube_deck());
  const std::string scene = write("scene.toml", replace(scene_text("cube.inp"), "= 0.49", "= \"soft\""));
  expect_input_error(scene, scene, 6, "must be a number");
}

TEST_F(CliErrors, UnknownKey) {
  write("cube.inp", cube_deck());
  const std::string scene = write("scene.toml", replace(scene_text("cube.inp"), "density = 1.04", "density = 1.04\ncolour = 3"));
  expect_input_error(scene, scene, 8, "colour");
}

TEST_F(CliErrors, InvertedElement) {
  const std::string inp = write("cube.inp", cube_deck(true));
  expect_input_error(write("scene.toml", scene_text("cube.inp")), inp, 0, "element 1 is inverted");
}

// `info` builds only what it prints (no matrices) but rejects what building
// the whole model rejects, with the same line as a command that solves
TEST_F(CliErrors, InfoRejectsWhatTheModelBuildRejects) {
  const std::string inverted_inp = write("inverted.inp", cube_deck(true));
  const std::string inverted = write("inverted.toml", scene_text("inverted.inp"));
  write("cube.inp", cube_deck());
  // a collider's surface must lie in the mesh (embedded when the model is built)
  const std::string far_obj = write("far.obj", "v 5 5 5\nv 6 5 5\nv 5 6 5\nv 5 5 6\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string far = write("far.toml", scene_text("cube.inp") +
                                                "[[surface]]\nname = \"skin\"\nfile = \"far.obj\"\n"
                                                "[[collider]]\nshape = \"plane\"\npoint = [0.0, 0.0, -1.0]\n"
                                                "normal = [0.0, 0.0, 1.0]\nstiffness = 1e5\nsurfaces = [\"skin\"]\n");
  struct Bad {
    std::string scene, file, words;
  };
  for (const Bad& bad : {Bad{inverted, inverted_inp, "element 1 is inverted"}, Bad{far, far, "outside the mesh"}}) {
    const auto info = run_myofem("info '" + bad.scene + "'", m_dir.string());
    const auto statics = run_myofem("static '" + bad.scene + "' --csv '" + (m_dir / "out.csv").string() + "'", m_dir.string());
    EXPECT_EQ(info.exit_code, 2) << info.err;
    EXPECT_EQ(info.out, "") << info.out;
    EXPECT_EQ(info.err.rfind("error: " + bad.file + ":", 0), 0u) << info.err;
    EXPECT_NE(info.err.find(bad.words), std::string::npos) << info.err;
    EXPECT_EQ(std::count(info.err.begin(), info.err.end(), '\n'), 1) << info.err;
    EXPECT_EQ(statics.exit_code, 2) << statics.err;
    EXPECT_EQ(info.err, statics.err);
  }
}

// An output that cannot be written is refused before the work (the scene is
// not even loaded: a broken scene would otherwise be reported first)
TEST_F(CliErrors, UnwritableOutputIsRefusedBeforeTheWork) {
  const std::string scene = write("scene.toml", "not a scene");
  const std::string lost = (m_dir / "no_such_dir" / "out.csv").string();
  const std::string dir = m_dir.string();
  for (const std::string& command :
       {"static '" + scene + "' --csv '" + lost + "'", "simulate '" + scene + "' --csv '" + lost + "'",
        "simulate '" + scene + "' --csv '" + (m_dir / "ok.csv").string() + "' --displacements '" + lost + "'",
        "simulate '" + scene + "' --cache '" + dir + "'", "modes '" + scene + "' --csv '" + lost + "'",
        "experiment tension-length '" + scene + "' --csv '" + lost + "'",
        "experiment quick-release '" + scene + "' --csv '" + lost + "'"}) {
    const auto r = run_myofem(command, dir);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("cannot write file: "), std::string::npos) << command << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST_F(CliErrors, UsageErrorExitsTwo) {
  const auto r = run_myofem("frobnicate", m_dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
}

// An empty name (an unset shell variable) is a usage error, never a silent
// "no output": before, `simulate --csv ""` exited 0 and wrote nothing
TEST_F(CliErrors, EmptyNamesAreRefused) {
  write("cube.inp", cube_deck());
  const std::string scene = write("scene.toml", scene_text("cube.inp"));
  const std::string dir = m_dir.string();
  for (const std::string& command :
       {"simulate '" + scene + "' --csv ''", "simulate '" + scene + "' --csv a.csv --nset ''", std::string("static '' --csv a.csv"),
        "static '" + scene + "' --csv ''", "render '" + scene + "' -o ''", "render '" + scene + "' -o f --movie ''",
        "modes '" + scene + "' --csv ''", "export '" + scene + "' --from-cache c --pc2 ''"}) {
    const auto r = run_myofem(command, dir);
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("must not be empty"), std::string::npos) << command << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(fs::exists(m_dir / "a.csv"));
}

// Numbers too long for an integer are out of range, not an internal error
// (before: `error: stol`, exit 1)
TEST_F(CliErrors, HugeFrameRangeAndSizeAreOutOfRange) {
  write("cube.inp", cube_deck());
  const std::string scene = write("scene.toml", scene_text("cube.inp") +
                                                    "[damping]\nmass = 1.0\n[simulation]\nduration = 0.05\n");
  const std::string dir = m_dir.string();
  const auto frames = run_myofem("render '" + scene + "' -o f --frames 99999999999999999999:999999999999999999999", dir);
  EXPECT_EQ(frames.exit_code, 2) << frames.err;
  EXPECT_EQ(frames.err.rfind("error: " + scene + ": --frames", 0), 0u) << frames.err;
  EXPECT_NE(frames.err.find("the clip has 2 frames"), std::string::npos) << frames.err;
  const auto size = run_myofem("render '" + scene + "' -o f --size 100000x100000", dir);
  EXPECT_EQ(size.exit_code, 2) << size.err;
  EXPECT_NE(size.err.find("width and height must lie in 2..8192"), std::string::npos) << size.err;
  EXPECT_FALSE(fs::exists(m_dir / "f"));
}

// Finite loads whose solution overflows are a failed computation (exit 1, no
// CSV), not a CSV of NaN with exit 0 as before
TEST_F(CliErrors, StaticDisplacementsThatOverflowFailWithoutACsv) {
  write("cube.inp", cube_deck() + "*NSET, NSET=TOP\n5, 6, 7, 8\n");
  const std::string scene = write("scene.toml", scene_text("cube.inp") +
                                                    "[[nodal_load]]\nnset = \"TOP\"\nforce = [1e308, 1e308, 0.0]\n");
  const std::string csv = (m_dir / "out.csv").string();
  const auto r = run_myofem("static '" + scene + "' --csv '" + csv + "'", m_dir.string());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("error: static: the displacements overflow double precision", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(csv));
}
