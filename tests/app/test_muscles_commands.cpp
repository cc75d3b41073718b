// The commands on a scene of several muscles, through the real binary: each
// muscle's force column of `simulate --csv` against the same muscle simulated
// as a scene of its own, `static --csv` with its muscle column against the
// muscle alone, `info`'s muscle list, `--displacements` named by muscle, and
// what is refused (a per-muscle entry that names none; `modes`); an
// experiment on one muscle of several (--muscle) against it alone.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "run_command.hpp"

using myofem::testing::read_numeric_csv;
using myofem::testing::read_text;
using myofem::testing::run_myofem;

namespace {

std::string path_of(const std::string& name) {
  return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_muscles_" + name;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = path_of(name);
  std::ofstream(path) << text;
  return path;
}

// a bar held at its base by one tendon group and pulled at its end by a clamp (measured)
const std::string bar_mesh = "generator = \"box\"\nsize = [1.0, 1.0, 4.0]\ndivisions = [1, 1, 2]\n";
const std::string bar_material = "model = \"linear\"\nyoungs_modulus = 3e4\npoisson_ratio = 0.45\ndensity = 1.04\n";
std::string fibers(bool active) {
  return std::string("max_isometric_force = 1e5\nforce_velocity = false\n") +
         (active ? "activation = [[0.0, 0.0], [0.1, 1.0]]\n" : "activation = [[0.0, 0.0]]\n");
}
const std::string common = "[gravity]\nacceleration = [0.0, -980.0, 0.0]\n[damping]\nmass = 5.0\nstiffness = 1e-3\n"
                           "[simulation]\nduration = 0.3\noutput_interval = 0.05\nrtol = 1e-7\natol = 1e-9\n";
std::string tendons(const std::string& muscle_key) {
  return "[[tendon]]\n" + muscle_key + "nset = \"ZMIN\"\ndirection = [0.0, 0.0, -1.0]\nrest_length = 0.5\n[[tendon]]\n" +
         muscle_key + "nset = \"ZMAX\"\ndirection = [0.0, 0.0, 1.0]\nrest_length = 0.5\nmeasure = true\n";
}
std::string alone(double x, bool active) {
  return "[mesh]\n" + bar_mesh + "origin = [" + std::to_string(x) + ", -0.5, 0.0]\n[material]\n" + bar_material +
         "[muscle]\n" + fibers(active) + tendons("") + common;
}
std::string entry(const std::string& name, double x, bool active) {
  return "[[muscles]]\nname = \"" + name + "\"\n[muscles.mesh]\n" + bar_mesh + "origin = [" + std::to_string(x) +
         ", -0.5, 0.0]\n[muscles.material]\n" + bar_material + "[muscles.fibers]\n" + fibers(active);
}
const std::string both = entry("active", 0.0, true) + entry("passive", 10.0, false) + tendons("muscle = \"active\"\n") +
                         tendons("muscle = \"passive\"\n") + common;

/// Column `name` of a CSV's rows.
std::vector<double> column(const std::string& header, const std::vector<std::vector<double>>& rows, const std::string& name) {
  std::stringstream fields(header);
  int index = 0;
  for (std::string f; std::getline(fields, f, ','); ++index)
    if (f == name) {
      std::vector<double> out;
      for (const auto& row : rows) out.push_back(row[index]);
      return out;
    }
  ADD_FAILURE() << "no column " << name << " in " << header;
  return {};
}

}  // namespace

TEST(MusclesCommands, EachMusclesForceColumnIsItsForceAlone) {
  const std::string scene = write("both.toml", both), csv = path_of("both.csv"), nodal = path_of("both_u.csv");
  auto r = run_myofem("simulate '" + scene + "' --csv '" + csv + "' --displacements '" + nodal + "'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = read_numeric_csv(csv, header);
  EXPECT_EQ(header, "time_s,force_dyn_active,force_dyn_passive,activation_active,activation_passive");
  EXPECT_EQ(read_text(nodal).rfind("time_s,ux_active_1,uy_active_1,uz_active_1,", 0), 0u);
  EXPECT_NE(read_text(nodal).find(",ux_passive_1,"), std::string::npos);
  double worst = 0.0, largest = 0.0;
  for (const auto& [name, x, active] : {std::tuple{"active", 0.0, true}, std::tuple{"passive", 10.0, false}}) {
    const std::string one = write(std::string(name) + ".toml", alone(x, active)), one_csv = path_of(std::string(name) + ".csv");
    r = run_myofem("simulate '" + one + "' --csv '" + one_csv + "'", ::testing::TempDir());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string one_header;
    const auto one_rows = read_numeric_csv(one_csv, one_header);
    const auto mine = column(header, rows, std::string("force_dyn_") + name), theirs = column(one_header, one_rows, "force_dyn");
    ASSERT_EQ(mine.size(), theirs.size());
    for (std::size_t k = 0; k < mine.size(); ++k) {
      worst = std::max(worst, std::abs(mine[k] - theirs[k]));
      largest = std::max(largest, std::abs(theirs[k]));
    }
  }
  std::printf("[ muscles  ] largest force %.5g dyne; together and alone differ by %.3g dyne\n", largest, worst);
  EXPECT_GT(largest, 1e3);
  EXPECT_LT(worst, 1e-4 * largest);
}

TEST(MusclesCommands, StaticNamesEachNodesMuscleAndInfoListsThem) {
  const std::string scene = write("static.toml", both), csv = path_of("static.csv");
  auto r = run_myofem("static '" + scene + "' --csv '" + csv + "'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string one = write("static_alone.toml", alone(10.0, false)), one_csv = path_of("static_alone.csv");
  r = run_myofem("static '" + one + "' --csv '" + one_csv + "'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // the passive muscle's rows, its muscle column dropped, are its static alone
  std::istringstream together(read_text(csv)), by_itself(read_text(one_csv));
  std::string line, other;
  std::getline(together, line);
  EXPECT_EQ(line, "muscle,node,x,y,z,ux,uy,uz");
  std::getline(by_itself, other);
  int compared = 0;
  double worst = 0.0;
  while (std::getline(together, line)) {
    if (line.rfind("passive,", 0) != 0) continue;
    ASSERT_TRUE(std::getline(by_itself, other));
    std::stringstream a(line.substr(8)), b(other);
    for (std::string fa, fb; std::getline(a, fa, ',') && std::getline(b, fb, ',');)
      worst = std::max(worst, std::abs(std::stod(fa) - std::stod(fb)));
    ++compared;
  }
  EXPECT_EQ(compared, 32);  // 2 bricks: 32 nodes
  EXPECT_LT(worst, 1e-9);
  r = run_myofem("info '" + scene + "'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("{\"name\": \"active\", \"nodes\": 32, \"elements\": 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("{\"name\": \"passive\", \"nodes\": 32"), std::string::npos) << r.out;
}

TEST(MusclesCommands, RefusesAnEntryWithoutItsMuscleAndModes) {
  const std::string bad = both + "[[nodal_load]]\nnset = \"ZMAX\"\nforce = [0.0, 1.0, 0.0]\n";
  const std::string scene = write("bad.toml", bad);
  auto r = run_myofem("simulate '" + scene + "' --csv '" + path_of("bad.csv") + "'", ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("error: " + scene + ":", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("[[nodal_load]] muscle: missing"), std::string::npos) << r.err;
  r = run_myofem("modes '" + write("modes.toml", both) + "'", ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not supported yet"), std::string::npos) << r.err;
}

// an experiment on one muscle of several (--muscle) is the experiment on that
// muscle's scene alone, byte for byte
TEST(MusclesCommands, AnExperimentOnOneMuscleOfSeveralIsItAlone) {
  std::string frog = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_tension_length.toml");
  const std::string single = write("frog.toml", frog);
  frog.replace(frog.find("[mesh]"), 6, "[[muscles]]\nname = \"frog\"\n[muscles.mesh]");
  frog.replace(frog.find("[material]"), 10, "[muscles.material]");
  frog.replace(frog.find("[muscle]"), 8, "[muscles.fibers]");
  for (std::size_t at = frog.find("[[tendon]]"); at != std::string::npos; at = frog.find("[[tendon]]", at + 1))
    frog.insert(at + 10, "\nmuscle = \"frog\"");
  // a second muscle, far away, written first
  const std::string other = entry("other", 20.0, false);
  const std::string several = write("frogs.toml", other + frog.substr(frog.find("[[muscles]]")));
  const std::string a = path_of("alone.csv"), b = path_of("several.csv");
  auto r = run_myofem("experiment tension-length '" + single + "' --csv '" + a + "' --lengths 4", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_myofem("experiment tension-length '" + several + "' --csv '" + b + "' --lengths 4 --muscle frog",
                 ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(a), read_text(b));
  EXPECT_GT(read_text(a).size(), 100u);
  r = run_myofem("experiment tension-length '" + several + "' --csv '" + b + "'", ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("name it with --muscle (the scene's are other, frog)"), std::string::npos) << r.err;
  r = run_myofem("experiment tension-length '" + single + "' --csv '" + b + "' --muscle frog", ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--muscle: the scene has one muscle"), std::string::npos) << r.err;
}

namespace {

/// The worst differences of the elbow angle (deg) and the measured force
/// (dyne) between two runs' CSVs, and their largest values in the first.
struct ElbowDifference {
  double angle = 0.0, force = 0.0, largest_angle = 0.0, largest_force = 0.0;
};

ElbowDifference elbow_difference(const std::string& a, const std::string& force_a, const std::string& b,
                                 const std::string& force_b) {
  std::string ha, hb;
  const auto ra = read_numeric_csv(a, ha), rb = read_numeric_csv(b, hb);
  const auto angle_a = column(ha, ra, "elbow_angle_deg"), angle_b = column(hb, rb, "elbow_angle_deg");
  const auto fa = column(ha, ra, force_a), fb = column(hb, rb, force_b);
  EXPECT_EQ(angle_a.size(), angle_b.size());
  ElbowDifference d;
  for (std::size_t k = 0; k < std::min(angle_a.size(), angle_b.size()); ++k) {
    d.angle = std::max(d.angle, std::abs(angle_a[k] - angle_b[k]));
    d.force = std::max(d.force, std::abs(fa[k] - fb[k]));
    d.largest_angle = std::max(d.largest_angle, std::abs(angle_a[k]));
    d.largest_force = std::max(d.largest_force, std::abs(fa[k]));
  }
  return d;
}

}  // namespace

// a [joint] driven through [[joint.tendons]] by the one muscle of a scene of
// [[muscles]] moves as the single-muscle [joint] does (JointedMuscleSystem),
// to integrator tolerance: its tendons damp themselves by the same law, with
// the same default; [joint] tendon_damping_ratio means the same in both, and
// an entry's damping_ratio is that of its tendons.
TEST(MusclesCommands, AJointDrivenByOneOfTheMusclesMovesAsTheSingleMusclesJoint) {
  std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/biceps_flexion_dynamic.toml");
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("duration = 2.0", "duration = 0.6");
  const std::size_t cut = text.find("\n[[surface]]");
  text = text.substr(0, cut) + "\n";  // the surfaces are drawn only; their paths are relative
  const std::string single_text = text;
  replace("[mesh]", "[[muscles]]\nname = \"biceps\"\n[muscles.mesh]");
  replace("[material]", "[muscles.material]");
  replace("[muscle]", "[muscles.fibers]");
  replace("[[tendon]]", "[[tendon]]\nmuscle = \"biceps\"");
  // the joint's tendon keys move into its [[joint.tendons]] entry
  replace("insertion = [1.8286, -4.0, 0.0]", "");
  replace("nset = \"YMIN\"", "");
  replace("tendon_max_force = 1.05986e8", "");
  const std::string several_text = text;
  const std::string entry = "[[joint.tendons]]\nmuscle = \"biceps\"\nnset = \"YMIN\"\ninsertion = [1.8286, -4.0, 0.0]\n"
                            "max_force = 1.05986e8\n";
  const auto simulate = [](const std::string& name, const std::string& scene) {
    const std::string csv = path_of(name + ".csv");
    const auto r = run_myofem("simulate '" + write(name + ".toml", scene) + "' --csv '" + csv + "'", ::testing::TempDir());
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
    return csv;
  };
  const auto with_joint_key = [](std::string scene, const std::string& key) {
    scene.replace(scene.find("[joint]\n"), 8, "[joint]\n" + key + "\n");
    return scene;
  };
  // the default damping ratio (1) on both sides
  const std::string single = simulate("elbow", single_text);
  const std::string several = simulate("elbow_muscles", several_text + entry);
  // another ratio, given once as the [joint]'s (both kinds of scene) and once as the entry's
  const std::string light = simulate("elbow_light", with_joint_key(single_text, "tendon_damping_ratio = 0.05"));
  const std::string light_joint =
      simulate("elbow_muscles_light_joint", with_joint_key(several_text, "tendon_damping_ratio = 0.05") + entry);
  const std::string light_entry = simulate("elbow_muscles_light_entry", several_text + entry + "damping_ratio = 0.05\n");

  const ElbowDifference same = elbow_difference(single, "force_dyn", several, "force_dyn_biceps");
  const ElbowDifference joint_key = elbow_difference(light, "force_dyn", light_joint, "force_dyn_biceps");
  const ElbowDifference entry_key = elbow_difference(light, "force_dyn", light_entry, "force_dyn_biceps");
  const ElbowDifference ratio = elbow_difference(single, "force_dyn", light, "force_dyn");
  std::printf("[ muscles  ] elbow to %.3f deg, shoulder tendon to %.4g dyne; the scene of [[muscles]] differs by %.2e deg, "
              "%.2e dyne (zeta 0.05: by %.2e deg as the [joint]'s, %.2e deg as the entry's; zeta 0.05 against 1: "
              "%.2e deg; forces by %.2e, %.2e dyne)\n",
              same.largest_angle, same.largest_force, same.angle, same.force, joint_key.angle, entry_key.angle, ratio.angle,
              joint_key.force, entry_key.force);
  EXPECT_GT(same.largest_angle, 1.0);
  for (const ElbowDifference* d : {&same, &joint_key, &entry_key}) {
    EXPECT_LT(d->angle, 2e-6 * d->largest_angle);
    EXPECT_LT(d->force, 2e-6 * d->largest_force);
  }
  // the ratio matters, beyond the tolerance above (the tissue's beta on these
  // tendons made the scenes differ by 1.2e-2 deg)
  EXPECT_GT(ratio.angle, 2e-5 * same.largest_angle);
}
