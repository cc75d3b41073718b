// The commands on a scene of several muscles, through the real binary: each
// muscle's force column of `simulate --csv` against the same muscle simulated
// as a scene of its own, `static --csv` with its muscle column against the
// muscle alone, `info`'s muscle list, `--displacements` named by muscle, and
// what is refused (a per-muscle entry that names none, bad [[joint.tendons]]
// entries); muscle_penetration_cm with and without [muscle_contact]; the
// cache and its export against --displacements; an
// experiment on one muscle of several (--muscle) against it alone.

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include <algorithm>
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

/// The two bars, the active one's fibers with a force, and a dynamic [joint] below them.
std::string two_bars_with_joint() {
  return both + "[joint]\ncoupling = \"dynamic\"\nhinge = [0.0, 0.0, -2.0]\naxis = [1.0, 0.0, 0.0]\nmass = 100.0\n"
                "hand = [0.0, 0.0, -10.0]\n";
}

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
  EXPECT_EQ(header, "time_s,force_dyn_active,force_dyn_passive,activation_active,activation_passive,muscle_penetration_cm");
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

TEST(MusclesCommands, RefusesAnEntryWithoutItsMuscle) {
  const std::string bad = both + "[[nodal_load]]\nnset = \"ZMAX\"\nforce = [0.0, 1.0, 0.0]\n";
  const std::string scene = write("bad.toml", bad);
  auto r = run_myofem("simulate '" + scene + "' --csv '" + path_of("bad.csv") + "'", ::testing::TempDir());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("error: " + scene + ":", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("[[nodal_load]] muscle: missing"), std::string::npos) << r.err;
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

// simulate --csv's muscle_penetration_cm on the two crossing muscles under
// gravity (before the upper one is activated): with [muscle_contact] no
// point of either is ever inside the other by more than the 0.05 cm;
// without it the upper one's nodes pass through the lower one, deeper than
// half its half-thickness (0.5 cm: a node is at most that deep in the 1 cm bar)
TEST(MusclesCommands, MusclePenetrationStaysUnderTheToleranceOnlyWithContact) {
  const std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/two_muscles_crossing.toml");
  const std::string relaxed = text.substr(0, text.find("[simulation]")) +
                              "[simulation]\nduration = 0.5\noutput_interval = 0.02\nrtol = 1e-5\natol = 1e-7\n";
  const std::size_t start = relaxed.find("\n[muscle_contact]");
  ASSERT_NE(start, std::string::npos);
  const std::string without = relaxed.substr(0, start) + relaxed.substr(relaxed.find("\n[", start + 1));
  double deepest[2] = {0.0, 0.0};
  std::size_t rows = 0;
  for (int contact = 0; contact < 2; ++contact) {
    const std::string name = contact ? "crossing" : "crossing_without";
    const std::string csv = path_of(name + ".csv");
    const auto r = run_myofem("simulate '" + write(name + ".toml", contact ? relaxed : without) + "' --csv '" + csv + "'",
                              ::testing::TempDir());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string header;
    const auto table = read_numeric_csv(csv, header);
    const auto depth = column(header, table, "muscle_penetration_cm");
    rows = depth.size();
    for (double d : depth) {
      EXPECT_GE(d, 0.0);
      deepest[contact] = std::max(deepest[contact], d);
    }
  }
  std::printf("[ muscles  ] muscle_penetration_cm at worst %.4f with [muscle_contact], %.4f without (%zu rows)\n",
              deepest[1], deepest[0], rows);
  EXPECT_EQ(rows, 26u);
  EXPECT_LT(deepest[1], 0.05);
  EXPECT_GT(deepest[0], 0.25);
}

// a bad [[joint.tendons]] entry: exit 2, one line naming the scene file, the
// line of the offending key (of the entry where a key is missing) and the entry
TEST(MusclesCommands, RefusesBadJointTendonsEntriesWithTheirLine) {
  const std::string base = two_bars_with_joint();
  struct Case {
    std::string entry, key, words;  // key: the line expected ("" the entry's header)
  };
  const std::string nset = "nset = \"ZMAX\"\n", at = "insertion = [0.5, 0.0, 6.0]\n";
  const std::vector<Case> cases = {
      {nset + at, "", "muscle: missing"},
      {"muscle = \"middle\"\n" + nset + at, "muscle", "no muscle named 'middle'"},
      {"muscle = \"active\"\nnset = \"NOPE\"\n" + at, "nset", "unknown node set 'NOPE'"},
      {"muscle = \"active\"\n" + at, "", "nset: missing"},
      {"muscle = \"active\"\n" + nset, "", "insertion: missing"},
      {"muscle = \"active\"\n" + nset + "insertion = [nan, 0.0, 6.0]\n", "insertion", "array of 3 numbers"},
      {"muscle = \"active\"\n" + nset + "insertion = [0.5, inf, 6.0]\n", "insertion", "array of 3 numbers"},
      {"muscle = \"active\"\n" + nset + "insertion = [0.5, 0.0]\n", "insertion", "array of 3 numbers"},
      {"muscle = \"active\"\n" + nset + "insertion = [5.0, 0.0, -2.0]\n", "insertion", "hinge axis"},
      {"muscle = \"active\"\n" + nset + "insertion = [0.0, -0.5, 4.0]\n", "insertion", "coincides with a node"},
      {"muscle = \"active\"\n" + nset + at + "max_force = -1.0\n", "max_force", "must be > 0"},
      {"muscle = \"active\"\n" + nset + at + "max_force = nan\n", "max_force", "finite"},
      {"muscle = \"passive\"\n" + nset + at + "max_force = 0.0\n", "max_force", "must be > 0"},
      {"muscle = \"active\"\n" + nset + at + "rest_length = -1.0\n", "rest_length", "must be > 0"},
      {"muscle = \"active\"\n" + nset + at + "rest_length = inf\n", "rest_length", "finite"},
      {"muscle = \"active\"\n" + nset + at + "damping_ratio = -0.5\n", "damping_ratio", "must be >= 0"},
      {"muscle = \"active\"\n" + nset + at + "damping_ratio = nan\n", "damping_ratio", ""},
      {"muscle = \"active\"\n" + nset + at + "dampng_ratio = 0.5\n", "dampng_ratio", "unknown key 'dampng_ratio'"},
  };
  int k = 0;
  for (const Case& c : cases) {
    const std::string text = base + "[[joint.tendons]]\n" + c.entry;
    const std::string path = write("bad_joint_tendons_" + std::to_string(k++) + ".toml", text);
    // the expected line: the key's within the entry, or the entry's header
    const std::size_t header = text.find("[[joint.tendons]]");
    const std::size_t key = c.key.empty() ? header : text.find("\n" + c.key + " =", header) + 1;
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(key), '\n'));
    const auto r = run_myofem("info '" + path + "'", ::testing::TempDir());
    EXPECT_EQ(r.exit_code, 2) << c.entry << r.err;
    EXPECT_EQ(r.err.rfind("error: " + path + ":" + std::to_string(line) + ": ", 0), 0u) << c.entry << r.err;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << c.entry << r.err;
    EXPECT_TRUE(c.words.rfind("unknown key", 0) == 0 || r.err.find("[[joint.tendons]]") != std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // the [joint]'s own tendon keys, which a scene of several muscles gives per entry, and no entry at all
  for (const auto& [extra, words] : {std::pair<std::string, std::string>{"insertion = [0.5, 0.0, 6.0]\n", "[[joint.tendons]] entries"},
                                     {"tendon_max_force = 1e5\n", "[[joint.tendons]] entries"},
                                     {"", "a [[joint.tendons]] entry for each muscle"}}) {
    std::string text = base;
    text.replace(text.find("[joint]\n"), 8, "[joint]\n" + extra);
    if (!extra.empty()) text += "[[joint.tendons]]\nmuscle = \"active\"\n" + nset + at;
    const std::string path = write("bad_joint_" + std::to_string(k++) + ".toml", text);
    const auto r = run_myofem("info '" + path + "'", ::testing::TempDir());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("error: " + path + ":", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// a scene of several muscles through --cache and export: every frame of the
// ParaView series holds every muscle's nodes, in the scene's order, as
// simulate --displacements writes them at the same times (ux_<muscle>_<id>)
TEST(MusclesCommands, TheCacheAndItsExportHoldEveryMusclesNodes) {
  const std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/two_muscles_crossing.toml");
  const std::string scene = write("cached.toml", text.substr(0, text.find("[simulation]")) +
                                                     "[simulation]\nduration = 0.3\noutput_interval = 0.1\n"
                                                     "rtol = 1e-5\natol = 1e-7\n");
  const std::string cache = path_of("cached.bin"), csv = path_of("cached.csv"), nodal = path_of("cached_u.csv");
  const std::string series = path_of("cached_vtu");
  auto r = run_myofem("simulate '" + scene + "' --cache '" + cache + "' --csv '" + csv + "' --displacements '" + nodal + "'",
                      ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_myofem("export '" + scene + "' --from-cache '" + cache + "' --vtu '" + series + "'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = read_numeric_csv(nodal, header);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(header.rfind("time_s,ux_lower_1,", 0), 0u);
  EXPECT_NE(header.find(",ux_upper_1,"), std::string::npos);
  int compared = 0;
  double worst = 0.0, largest = 0.0;
  for (int frame = 0; frame <= 9; frame += 3) {  // 30 fps: every third frame is an output (0.1 s)
    char name[64];  // the series is named after the scene's file
    std::snprintf(name, sizeof name, "/%d_muscles_cached_%04d.vtu", static_cast<int>(::getpid()), frame);
    const std::string vtu = read_text(series + name);
    const std::string tag = "Name=\"displacement\" NumberOfComponents=\"3\" format=\"ascii\">";
    const std::size_t start = vtu.find(tag);
    ASSERT_NE(start, std::string::npos) << name;
    std::istringstream values(vtu.substr(start + tag.size(), vtu.find("</DataArray>", start) - start - tag.size()));
    const std::vector<double>& row = rows[static_cast<std::size_t>(frame / 3)];
    std::size_t k = 1;
    for (double value; values >> value; ++k) {
      ASSERT_LT(k, row.size()) << name << ": more points than the scene's nodes";
      worst = std::max(worst, std::abs(value - row[k]));
      largest = std::max(largest, std::abs(row[k]));
    }
    EXPECT_EQ(k, row.size()) << name << ": every muscle's nodes";
    ++compared;
  }
  std::printf("[ muscles  ] %d frames of the exported cache against --displacements: %.2e cm of %.3f cm at worst\n",
              compared, worst, largest);
  EXPECT_EQ(compared, 4);
  EXPECT_GT(largest, 0.1);
  EXPECT_LT(worst, 1e-6 * largest);
}

// [reduction] in a scene of several muscles driving a dynamic joint: the same columns and full
// displacements as the full model, the joint's swing near the full one's, its --stats lines, a cache
TEST(MusclesCommands, ReducedDynamicsDrivesTheSharedJointAsTheFullModel) {
  const std::string scene = two_bars_with_joint() +
                            "[[joint.tendons]]\nmuscle = \"active\"\nnset = \"ZMAX\"\ninsertion = [0.5, 0.0, 6.0]\n"
                            "max_force = 1e6\n";
  const std::string full = write("full.toml", scene), reduced = write("reduced.toml", scene + "[reduction]\nmodes = 12\n");
  const std::string full_csv = path_of("full.csv"), reduced_csv = path_of("reduced.csv"),
                    full_u = path_of("full_u.csv"), reduced_u = path_of("reduced_u.csv"), cache = path_of("reduced.cache");
  auto r = run_myofem("simulate '" + full + "' --csv '" + full_csv + "' --displacements '" + full_u + "'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_myofem("simulate '" + reduced + "' --csv '" + reduced_csv + "' --displacements '" + reduced_u + "' --cache '" +
                     cache + "' --stats",
                 ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE((r.out + r.err).find("reduction: basis "), std::string::npos) << r.out << r.err;
  EXPECT_NE((r.out + r.err).find("steps"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(cache));
  std::string full_header, reduced_header;
  const auto full_rows = read_numeric_csv(full_csv, full_header), reduced_rows = read_numeric_csv(reduced_csv, reduced_header);
  EXPECT_EQ(reduced_header, full_header);
  EXPECT_EQ(read_text(reduced_u).substr(0, 200), read_text(full_u).substr(0, 200));  // every muscle's nodes
  const auto expected = column(full_header, full_rows, "elbow_angle_deg"), found = column(reduced_header, reduced_rows, "elbow_angle_deg");
  ASSERT_EQ(found.size(), expected.size());
  double worst = 0.0, swing = 0.0;
  for (std::size_t k = 0; k < found.size(); ++k) {
    worst = std::max(worst, std::abs(found[k] - expected[k]));
    swing = std::max(swing, std::abs(expected[k] - expected[0]));
  }
  std::printf("[ muscles  ] reduced joint: swing %.4g deg, off the full model's by %.3g deg\n", swing, worst);
  EXPECT_GT(swing, 1.0);
  EXPECT_LT(worst, 5e-3 * swing);  // 2.2e-3 measured
}
