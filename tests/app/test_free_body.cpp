// A body that nothing holds against some rigid motion through the real
// command: `static` refuses it before solving (exit 2, naming the motions),
// whatever holds the rest; tendons, colliders and a dynamic [joint] hold a
// body; `modes` of a free body reports the rigid modes at frequency 0, and
// its elastic modes match CalculiX's free-free frequencies of the same deck
// (tests/data/ccx/block_free_modes.dat, ccx's own 7-digit output).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace fs = std::filesystem;
using myofem::testing::read_numeric_csv;
using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

class FreeBody : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::path(::testing::TempDir()) /
            ("free_body_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (m_dir / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::string path(const std::string& name) const { return (m_dir / name).string(); }
  fs::path m_dir;
};

const char* const frog_box =
    "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 6.0]\ndivisions = [1, 1, 4]\norigin = [-0.5, -0.5, 0.0]\n"
    "[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\npoisson_ratio = 0.49\ndensity = 1.04\n";

/// One C3D20 brick, the unit cube, with the node set EDGE on its edge x = y = 0.
std::string unit_brick_deck() {
  const double corners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  std::ostringstream deck;
  deck << "*NODE\n";
  for (int i = 0; i < 8; ++i) deck << i + 1 << ", " << corners[i][0] << ", " << corners[i][1] << ", " << corners[i][2] << "\n";
  for (int i = 0; i < 12; ++i) {
    const double* a = corners[edges[i][0]];
    const double* b = corners[edges[i][1]];
    deck << i + 9 << ", " << 0.5 * (a[0] + b[0]) << ", " << 0.5 * (a[1] + b[1]) << ", " << 0.5 * (a[2] + b[2]) << "\n";
  }
  // 16 entries on the first line, ending in a comma, the rest on the next
  deck << "*ELEMENT, TYPE=C3D20, ELSET=EALL\n1";
  for (int i = 1; i <= 20; ++i) deck << (i == 16 ? ",\n" : ", ") << i;
  deck << "\n*NSET, NSET=EDGE\n1, 5, 17\n";
  return deck.str();
}

/// ccx's frequencies (cycles/time column) from its .dat eigenvalue table.
std::vector<double> ccx_frequencies(const std::string& dat) {
  std::vector<double> hz;
  std::istringstream in(read_text(dat));
  const std::regex row(R"(^\s*(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$)");
  for (std::string line; std::getline(in, line);) {
    if (line.find("P A R T I C I P A T I O N") != std::string::npos) break;
    std::smatch m;
    if (std::regex_match(line, m, row)) hz.push_back(std::stod(m[4].str()));
  }
  return hz;
}

}  // namespace

TEST_F(FreeBody, StaticRefusesAFreeBodyNamingEveryRigidMotion) {
  // the issue's deck: gravity and a nodal load, nothing held
  const std::string scene = write("free.toml", std::string(frog_box) +
                                                   "[gravity]\nacceleration = [0.0, -980.0, 0.0]\n"
                                                   "[[nodal_load]]\nnset = \"ZMAX\"\nforce = [0.0, 0.0, 10.0]\n");
  const auto r = run_myofem("static '" + scene + "' --csv '" + path("u.csv") + "'", m_dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "error: " + scene +
                       ": nothing holds the body against translation along x, y, z and rotation about x, y, z: add "
                       "[[fixed]] nodes, tendons or a collider\n");
  EXPECT_FALSE(fs::exists(path("u.csv")));
}

TEST_F(FreeBody, ALineOfFixedNodesLeavesTheRotationAboutIt) {
  write("brick.inp", unit_brick_deck());
  const std::string scene =
      write("line.toml",
            "[mesh]\nfile = \"brick.inp\"\n[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\n"
            "poisson_ratio = 0.3\ndensity = 1.0\n[gravity]\nacceleration = [0.0, -980.0, 0.0]\n[[fixed]]\nnset = \"EDGE\"\n");
  const auto r = run_myofem("static '" + scene + "'", m_dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("nothing holds the body against rotation about z through (0, 0, 0.5)"), std::string::npos)
      << r.err;
}

TEST_F(FreeBody, TendonsToWorldAnchorsHoldIt) {
  // slack at rest, so Newton cannot start: continuation brings the tendons taut
  const std::string scene = write(
      "tendons.toml", std::string(frog_box) +
                          "[gravity]\nacceleration = [0.0, -980.0, 0.0]\n"
                          "[[tendon]]\nnset = \"ZMIN_CORNERS\"\ndirection = [0.0, 0.0, -1.0]\nrest_length = 0.5\n"
                          "max_force = 2.77e5\n"
                          "[[tendon]]\nnset = \"ZMAX_CORNERS\"\ndirection = [0.0, 0.0, 1.0]\nrest_length = 0.5\n"
                          "max_force = 2.77e5\n");
  const auto r = run_myofem("static '" + scene + "'", m_dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(FreeBody, TendonsAtOneNodeLeaveTheRotationsAboutIt) {
  // the corner (1, 1, 1) of the unit brick
  write("brick.inp", unit_brick_deck() + "*NSET, NSET=ONE\n7\n");
  const std::string deck_scene =
      write("one_node_deck.toml",
            "[mesh]\nfile = \"brick.inp\"\n[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\n"
            "poisson_ratio = 0.3\ndensity = 1.0\n[gravity]\nacceleration = [0.0, 0.0, -980.0]\n"
            "[[tendon]]\nnset = \"ONE\"\ndirection = [0.0, 0.0, 1.0]\nrest_length = 0.5\nmax_force = 1e5\n");
  const auto r = run_myofem("static '" + deck_scene + "'", m_dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("nothing holds the body against rotation about x, y, z through (1, 1, 1)"), std::string::npos)
      << r.err;
}

TEST_F(FreeBody, CollidersHoldABodyPressedIntoACorner) {
  // a block falling into the corner of a floor and two walls (frictionless)
  auto plane = [](const std::string& name, const std::string& point, const std::string& normal) {
    return "[[collider]]\nname = \"" + name + "\"\nshape = \"plane\"\npoint = " + point + "\nnormal = " + normal +
           "\nstiffness = 1e5\n";
  };
  const std::string block =
      "[mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 1.0]\ndivisions = [1, 1, 1]\n"
      "[material]\nmodel = \"linear\"\nyoungs_modulus = 1e4\npoisson_ratio = 0.3\ndensity = 1.0\n";
  const std::string floor = plane("floor", "[0.0, 0.0, -0.05]", "[0.0, 0.0, 1.0]");
  const std::string walls = plane("wall_x", "[-0.05, 0.0, 0.0]", "[1.0, 0.0, 0.0]") +
                            plane("wall_y", "[0.0, -0.05, 0.0]", "[0.0, 1.0, 0.0]");
  const std::string corner =
      write("corner.toml", block + "[gravity]\nacceleration = [-300.0, -300.0, -900.0]\n" + floor + walls);
  const auto held = run_myofem("static '" + corner + "'", m_dir.string());
  EXPECT_EQ(held.exit_code, 0) << held.err;

  // on the floor alone, gravity normal to it: resting, not sliding (its mean
  // displacement along the floor is zero)
  const std::string resting = write("resting.toml", block + "[gravity]\nacceleration = [0.0, 0.0, -900.0]\n" + floor);
  const auto rest = run_myofem("static '" + resting + "' --csv '" + path("rest.csv") + "'", m_dir.string());
  ASSERT_EQ(rest.exit_code, 0) << rest.err;
  std::string header;
  const auto nodes = read_numeric_csv(path("rest.csv"), header);  // node,x,y,z,ux,uy,uz
  double mean_x = 0.0, mean_y = 0.0, sag = 0.0;
  for (const auto& n : nodes) {
    mean_x += n[4] / nodes.size();
    mean_y += n[5] / nodes.size();
    sag = std::min(sag, n[6]);
  }
  EXPECT_LT(sag, -0.01) << "it settles onto the floor";
  EXPECT_NEAR(mean_x, 0.0, 1e-9);
  EXPECT_NEAR(mean_y, 0.0, 1e-9);

  // gravity along the floor too: it would slide away
  const std::string sliding = write("sliding.toml", block + "[gravity]\nacceleration = [100.0, 0.0, -900.0]\n" + floor);
  const auto slide = run_myofem("static '" + sliding + "'", m_dir.string());
  EXPECT_EQ(slide.exit_code, 2) << slide.err;
  EXPECT_NE(slide.err.find("nothing holds the body against translation along x, y and rotation about z"),
            std::string::npos)
      << slide.err;
  EXPECT_NE(slide.err.find("frictionless"), std::string::npos) << slide.err;
}

TEST_F(FreeBody, ADynamicJointHoldsTheMuscleAKinematicOneDoesNot) {
  // the biceps with its shoulder tendons taken away: it hangs from the forearm's insertion
  std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/biceps_flexion_dynamic.toml");
  const auto tendon = text.find("[[tendon]]");
  text.erase(tendon, text.find("[joint]") - tendon);
  // the surfaces go too (the tables after them stay): statics needs none
  const auto surfaces = text.find("[[surface]]");
  text.erase(surfaces, text.find("\n[", text.rfind("[[surface]]")) + 1 - surfaces);
  const auto dynamic = run_myofem("static '" + write("hanging.toml", text) + "'", m_dir.string());
  EXPECT_EQ(dynamic.exit_code, 0) << dynamic.err;

  text = std::regex_replace(text, std::regex("\ncoupling = \"dynamic\""), "\ncoupling = \"kinematic\"");
  const auto kinematic = run_myofem("static '" + write("following.toml", text) + "'", m_dir.string());
  EXPECT_EQ(kinematic.exit_code, 2) << kinematic.err;
  EXPECT_NE(kinematic.err.find("nothing holds the body against translation along x, y, z and rotation about x, y, z"),
            std::string::npos)
      << kinematic.err;
}

TEST_F(FreeBody, ModesOfAFreeBodyAreRigidModesAtZeroThenCalculixsFreeFreeModes) {
  // block_mesh.inp with nothing held, as tests/data/ccx/block_free_modes.inp
  const std::string data = MYOFEM_TEST_DATA_DIR;
  fs::copy_file(data + "/ccx/block_mesh.inp", path("block_mesh.inp"));
  const std::string scene =
      write("free_block.toml",
            "[mesh]\nfile = \"block_mesh.inp\"\n[material]\nmodel = \"linear\"\nyoungs_modulus = 1000.0\n"
            "poisson_ratio = 0.49\ndensity = 1.04\n");
  const auto r = run_myofem("modes '" + scene + "' --count 12 --csv '" + path("modes.csv") + "'", m_dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("# 6 rigid-body modes: nothing holds the body against translation along x, y, z and rotation "
                       "about x, y, z; modes 1-6 at frequency 0"),
            std::string::npos)
      << r.err;
  std::string header;
  const auto rows = read_numeric_csv(path("modes.csv"), header);
  ASSERT_EQ(rows.size(), 12u);
  const std::vector<double> ccx = ccx_frequencies(data + "/ccx/block_free_modes.dat");
  ASSERT_EQ(ccx.size(), 12u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(rows[i][1], 0.0) << "mode " << i + 1;
  // ccx prints 7 significant digits (E14.7): half a unit of the last, plus its solver's 1e-7
  for (int i = 6; i < 12; ++i) EXPECT_NEAR(rows[i][1], ccx[i], 6e-7 * ccx[i]) << "mode " << i + 1;
}
