// `myofem modes` on a scene of several muscles, through the real command,
// against the single-muscle `modes` (JointedMuscleSystem and MuscleSystem,
// the other code path) as the reference:
// - two identical muscles far apart, uncoupled: each of the one muscle's
//   modes comes twice, at its frequency, once in each muscle (the whole of
//   its kinetic energy); their elastic bodies alone, free, give each one's
//   six rigid modes at 0 Hz;
// - a muscle driving a dynamic [joint] beside another far from it: the
//   modes are those of the jointed muscle's single-muscle scene together
//   with those of the other alone, the joint's swing among them (its energy
//   in the forearm, not in a muscle), each in its own muscle.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"

using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

std::string path_of(const std::string& name) {
  return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_muscles_modes_" + name;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = path_of(name);
  std::ofstream(path) << text;
  return path;
}

struct Mode {
  double hz = 0.0;
  std::string muscle;
  double share = 0.0;
};

/// `modes --csv` of a scene: its rows (muscle empty for one muscle).
std::vector<Mode> modes_of(const std::string& name, const std::string& scene, const std::string& flags) {
  const std::string csv = path_of(name + ".csv");
  const auto r = run_myofem("modes '" + write(name + ".toml", scene) + "' " + flags + " --csv '" + csv + "'",
                            ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  std::istringstream lines(read_text(csv));
  std::string header, line;
  std::getline(lines, header);
  const bool muscles = header.find(",muscle,muscle_share") != std::string::npos;
  std::vector<Mode> modes;
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::stringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
    Mode m;
    m.hz = std::stod(fields.at(1));
    if (muscles) {
      m.muscle = fields.at(fields.size() - 2);
      m.share = std::stod(fields.back());
    }
    modes.push_back(m);
  }
  return modes;
}

const std::string globals = "[gravity]\nacceleration = [0.0, -980.0, 0.0]\n[damping]\nmass = 1.0\nstiffness = 1e-3\n";

// a neo-Hookean bar along z held by tendons at both ends, its fibers active
std::string bar_body(double x, const std::string& prefix) {
  return "[" + prefix + "mesh]\ngenerator = \"box\"\nsize = [1.0, 1.0, 4.0]\ndivisions = [1, 1, 2]\norigin = [" +
         std::to_string(x) + ", -0.5, 0.0]\n[" + prefix +
         "material]\nmodel = \"neo_hookean\"\nyoungs_modulus = 3e4\npoisson_ratio = 0.45\ndensity = 1.04\n";
}
std::string bar_fibers(const std::string& table) {
  return "[" + table + "]\nmax_isometric_force = 1e5\nforce_velocity = false\nactivation = [[0.0, 0.3]]\n";
}
std::string bar_tendons(const std::string& muscle_key) {
  return "[[tendon]]\n" + muscle_key + "nset = \"ZMIN\"\ndirection = [0.0, 0.0, -1.0]\nrest_length = 0.5\n"
         "max_force = 1e5\n[[tendon]]\n" + muscle_key +
         "nset = \"ZMAX\"\ndirection = [0.0, 0.0, 1.0]\nrest_length = 0.5\nmax_force = 1e5\n";
}

// a short muscle along y, held at its top by a tendon, its bottom tied to a forearm hanging below the hinge
std::string flexor_body(const std::string& prefix) {
  return "[" + prefix + "mesh]\ngenerator = \"box\"\nsize = [1.0, 4.0, 1.0]\ndivisions = [1, 2, 1]\n"
         "origin = [0.5, 1.0, -0.5]\n[" + prefix +
         "material]\nmodel = \"neo_hookean\"\nyoungs_modulus = 1e5\npoisson_ratio = 0.45\ndensity = 1.04\n";
}
const std::string flexor_fibers =
    "max_isometric_force = 2e6\nfiber_direction = \"eta\"\nforce_velocity = false\nactivation = [[0.0, 0.3]]\n";
const std::string forearm = "[joint]\ncoupling = \"dynamic\"\nhinge = [0.0, 0.0, 0.0]\naxis = [0.0, 0.0, 1.0]\n"
                            "limits_deg = [-60.0, 60.0]\nmass = 500.0\nhand = [0.5, -20.0, 0.0]\nhand_mass = 200.0\n"
                            "damping = 1e4\n";

void expect_same_frequency(double a, double b, const std::string& what) {
  EXPECT_LT(std::abs(a - b), 1e-8 * std::max(std::abs(b), 1.0)) << what << ": " << a << " against " << b;
}

}  // namespace

TEST(MusclesModes, TwoIdenticalUncoupledMusclesHaveEachModeOfOneTwiceOncePerMuscle) {
  const std::string alone = bar_body(0.0, "") + bar_fibers("muscle") + bar_tendons("") + globals;
  const std::string pair = "[[muscles]]\nname = \"left\"\n" + bar_body(0.0, "muscles.") + bar_fibers("muscles.fibers") +
                           "[[muscles]]\nname = \"right\"\n" + bar_body(10.0, "muscles.") +
                           bar_fibers("muscles.fibers") + bar_tendons("muscle = \"left\"\n") +
                           bar_tendons("muscle = \"right\"\n") + globals;
  for (const std::string flags : {"--count 8", "--count 8 --elastic"}) {
    SCOPED_TRACE(flags);
    const bool elastic = flags.find("elastic") != std::string::npos;
    const std::vector<Mode> one = modes_of("alone", alone, flags);
    const std::vector<Mode> two = modes_of("pair", pair, elastic ? "--count 16 --elastic" : "--count 16");
    ASSERT_EQ(one.size(), 8u);
    ASSERT_EQ(two.size(), 16u);
    if (elastic) {
      // free bodies: each muscle's six rigid motions at exactly 0 Hz, as for the one
      for (int k = 0; k < 6; ++k) EXPECT_EQ(one[k].hz, 0.0);
      for (int k = 0; k < 12; ++k) EXPECT_EQ(two[k].hz, 0.0);
    }
    for (std::size_t k = 0; k < one.size(); ++k) {
      expect_same_frequency(two[2 * k].hz, one[k].hz, "mode " + std::to_string(2 * k + 1));
      expect_same_frequency(two[2 * k + 1].hz, one[k].hz, "mode " + std::to_string(2 * k + 2));
    }
    // each frequency of the one (a square bar's bendings come in equal pairs
    // already) as often in each muscle, wholly; the last such group may run
    // past the list
    for (std::size_t first = 0; first < two.size();) {
      std::size_t end = first;
      int left = 0, right = 0;
      for (; end < two.size() && std::abs(two[end].hz - two[first].hz) <= 1e-8 * two[first].hz; ++end) {
        left += two[end].muscle == "left";
        right += two[end].muscle == "right";
        if (two[end].hz > 0.0) EXPECT_GT(two[end].share, 1.0 - 1e-9) << "mode " << end + 1;
      }
      if (end < two.size() && two[first].hz > 0.0) EXPECT_EQ(left, right) << "modes " << first + 1 << "-" << end;
      first = end;
    }
  }
}

TEST(MusclesModes, AJointedMuscleBesideAnotherHasTheModesOfEachAlone) {
  const std::string jointed = flexor_body("") + "[muscle]\n" + flexor_fibers +
                              "[[tendon]]\nnset = \"YMAX\"\ndirection = [0.0, 1.0, 0.0]\nrest_length = 1.0\n" + globals +
                              forearm + "insertion = [1.2, -2.0, 0.1]\nnset = \"YMIN\"\ntendon_rest_length = 2.0\n";
  const std::string apart = bar_body(20.0, "") + bar_tendons("") + globals;
  const std::string both =
      "[[muscles]]\nname = \"flexor\"\n" + flexor_body("muscles.") + "[muscles.fibers]\n" + flexor_fibers +
      "[[muscles]]\nname = \"apart\"\n" + bar_body(20.0, "muscles.") +
      "[[tendon]]\nmuscle = \"flexor\"\nnset = \"YMAX\"\ndirection = [0.0, 1.0, 0.0]\nrest_length = 1.0\n" +
      bar_tendons("muscle = \"apart\"\n") + globals + forearm +
      "[[joint.tendons]]\nmuscle = \"flexor\"\nnset = \"YMIN\"\ninsertion = [1.2, -2.0, 0.1]\nrest_length = 2.0\n";
  const std::vector<Mode> flexor = modes_of("jointed", jointed, "--count 12");
  const std::vector<Mode> bar = modes_of("apart", apart, "--count 12");
  const std::vector<Mode> together = modes_of("both", both, "--count 12");
  ASSERT_EQ(together.size(), 12u);
  // the reference: both lists merged
  std::vector<std::pair<double, std::string>> expected;
  for (const Mode& m : flexor) expected.emplace_back(m.hz, "flexor");
  for (const Mode& m : bar) expected.emplace_back(m.hz, "apart");
  std::sort(expected.begin(), expected.end());
  int swing = 0;
  for (std::size_t k = 0; k < together.size(); ++k) {
    expect_same_frequency(together[k].hz, expected[k].first, "mode " + std::to_string(k + 1));
    EXPECT_EQ(together[k].muscle, expected[k].second) << "mode " << k + 1;
    if (together[k].share < 0.5) {
      // the forearm's swing: its energy is the body's, the flexor's the largest muscle share
      ++swing;
      EXPECT_EQ(together[k].muscle, "flexor");
    } else {
      EXPECT_GT(together[k].share, 0.99) << "mode " << k + 1;
    }
  }
  std::printf("[ muscles  ] swing %.6g Hz (alone %.6g Hz); %zu modes against both alone\n", together[0].hz,
              flexor[0].hz, together.size());
  EXPECT_EQ(swing, 1);
}
