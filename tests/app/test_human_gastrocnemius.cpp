// The paper's Fig. 16 (section 5.3) on scenes/human_gastrocnemius.toml,
// measured through the real command (`simulate --nset BELLY --displacements`):
//  - relaxed (t < 1.5 s) the belly sags along gravity, onto the soleus;
//  - activated it pulls taut: the sag across the leg axis (the line of action)
//    mostly goes, and the Achilles tendon carries what the lumped Zajac model
//    predicts at the measured muscle length, F0 cos(alpha) fL(l) fV(0);
//  - the fascia ties keep the back nodes close to where they were (without
//    them, a second, relaxed-only run, the back sags much farther);
//  - no node ever enters the soleus ellipsoid deeper than the contact margin.
// The collider's shape and the muscle constants are read from the scene with
// toml++; the distances to the ellipsoid are computed here, not by myofem.

#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

#include "muscle/zajac_curves.hpp"
#include "run_command.hpp"

using myofem::testing::read_numeric_csv;
using myofem::testing::run_myofem;

namespace {

using Vec3 = std::array<double, 3>;

const std::string scene_path = std::string(MYOFEM_SOURCE_DIR) + "/scenes/human_gastrocnemius.toml";
const std::string mesh_path = std::string(MYOFEM_SOURCE_DIR) + "/assets/human_gastrocnemius.inp";
constexpr double activation_time = 1.5;  // s, the scene's switch-on
constexpr double contact_tolerance = 0.05;  // cm, the collider's margin

Vec3 vec3(const toml::node* node) {
  const auto* a = node->as_array();
  return {a->get(0)->value<double>().value(), a->get(1)->value<double>().value(), a->get(2)->value<double>().value()};
}

/// Node coordinates and node sets of the scene's .inp (a plain reader: *NODE and *NSET lists).
struct InpMesh {
  std::map<long, Vec3> nodes;
  std::map<std::string, std::vector<long>> sets;
};

InpMesh read_inp(const std::string& path) {
  InpMesh mesh;
  std::istringstream in(myofem::testing::read_text(path));
  std::string block, set_name;
  const std::regex nset_header(R"(\*NSET,\s*NSET=(\w+))", std::regex::icase);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("**", 0) == 0) continue;
    if (line[0] == '*') {
      std::smatch m;
      block = std::regex_search(line, m, nset_header) ? "nset" : line.rfind("*NODE", 0) == 0 ? "node" : "other";
      if (block == "nset") set_name = m[1];
      continue;
    }
    std::vector<double> values;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');)
      if (f.find_first_not_of(" \t\r") != std::string::npos) values.push_back(std::stod(f));
    if (block == "node") mesh.nodes[static_cast<long>(values[0])] = {values[1], values[2], values[3]};
    if (block == "nset")
      for (double v : values) mesh.sets[set_name].push_back(static_cast<long>(v));
  }
  return mesh;
}

struct GastroRun {
  std::vector<std::vector<double>> rows;                 // time_s, force_dyn, activation, ux, uy, uz, penetration_cm
  std::map<double, std::map<long, Vec3>> displacements;  // time -> node -> u
  double wall_s = 0.0;
};

/// Reads `simulate --displacements`: time_s, then ux_<id>, uy_<id>, uz_<id> per node.
std::map<double, std::map<long, Vec3>> read_displacements(const std::string& path) {
  std::string header;
  const auto rows = read_numeric_csv(path, header);
  std::vector<long> ids;
  std::stringstream columns(header);
  for (std::string column; std::getline(columns, column, ',');)
    if (column.rfind("ux_", 0) == 0) ids.push_back(std::stol(column.substr(3)));
  EXPECT_EQ(header.rfind("time_s,ux_", 0), 0u) << header;
  std::map<double, std::map<long, Vec3>> out;
  for (const auto& row : rows) {
    EXPECT_EQ(row.size(), 1 + 3 * ids.size());
    for (std::size_t k = 0; k < ids.size() && 3 + 3 * k < row.size(); ++k)
      out[row[0]][ids[k]] = {row[1 + 3 * k], row[2 + 3 * k], row[3 + 3 * k]};
  }
  return out;
}

GastroRun simulated() {
  return [] {
    GastroRun r;
    const std::string csv = ::testing::TempDir() + "/human_gastrocnemius_" + std::to_string(::getpid()) + ".csv";
    const std::string nodes_csv = ::testing::TempDir() + "/human_gastrocnemius_nodes_" + std::to_string(::getpid()) + ".csv";
    const auto start = std::chrono::steady_clock::now();
    const auto result = run_myofem("simulate '" + scene_path + "' --csv '" + csv + "' --nset BELLY --displacements '" +
                                       nodes_csv + "'",
                                   ::testing::TempDir());
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(result.exit_code, 0) << result.err;
    std::string header;
    r.rows = read_numeric_csv(csv, header);
    EXPECT_EQ(header, "time_s,force_dyn,activation,ux,uy,uz,penetration_cm");
    r.displacements = read_displacements(nodes_csv);
    std::printf("simulate: %zu rows, %.2f s wall\n", r.rows.size(), r.wall_s);
    return r;
  }();
}

const std::vector<double>& row_at(const GastroRun& run, double time) {
  const std::vector<double>* best = &run.rows.front();
  for (const auto& row : run.rows)
    if (std::abs(row[0] - time) < std::abs((*best)[0] - time)) best = &row;
  return *best;
}

toml::table scene_table() { return toml::parse_file(scene_path); }

Vec3 unit_gravity() {
  const toml::table scene = scene_table();
  const Vec3 g = vec3(scene["gravity"]["acceleration"].node());
  const double n = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  return {g[0] / n, g[1] / n, g[2] / n};
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

TEST(HumanGastrocnemius, InfoDescribesTheScene) {
  const auto r = run_myofem("info '" + scene_path + "'", ::testing::TempDir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto count = [&](const std::string& key) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(r.out, m, std::regex("\"" + key + "\": ([0-9]+)"))) << key << " in " << r.out;
    return m.empty() ? -1 : std::stol(m[1]);
  };
  const InpMesh mesh = read_inp(mesh_path);
  EXPECT_EQ(count("nodes"), static_cast<long>(mesh.nodes.size()));
  EXPECT_GE(count("elements"), 4);
  EXPECT_EQ(count("dofs"), 3 * count("nodes"));
  EXPECT_GE(count("fibers"), 32);
  // the condyles' and Achilles' tendons at every end-face node, a fascia tie per back node
  EXPECT_EQ(count("tendons"),
            static_cast<long>(mesh.sets.at("PROXIMAL").size() + mesh.sets.at("DISTAL").size() + mesh.sets.at("POSTERIOR").size()));
  EXPECT_EQ(count("surfaces"), 4);
  EXPECT_NE(r.out.find("\"name\": \"soleus\", \"shape\": \"ellipsoid\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"material\": \"neo_hookean\""), std::string::npos);
}

namespace {

void check_sags_then_pulls_taut(const GastroRun& run) {
  const Vec3 g = unit_gravity();
  // the line of action runs along the leg (z): the sag across it is the part of u along gravity's y
  auto along_gravity = [&](const std::vector<double>& row) { return dot(g, {row[3], row[4], row[5]}); };
  auto across_axis = [&](const std::vector<double>& row) { return -row[4]; };  // toward the soleus (-y), cm
  const auto& relaxed = row_at(run, activation_time);
  const auto& taut = run.rows.back();
  std::printf("belly: relaxed (t = %.2f s) %.3f cm along gravity, %.3f cm across the axis; "
              "activated (t = %.2f s) %.3f cm along gravity, %.3f cm across\n",
              relaxed[0], along_gravity(relaxed), across_axis(relaxed), taut[0], along_gravity(taut), across_axis(taut));
  EXPECT_GT(along_gravity(relaxed), 0.2);   // sags, by more than a tenth of its 2.5 cm thickness
  EXPECT_GT(across_axis(relaxed), 0.2);
  EXPECT_LT(across_axis(taut), 0.25 * across_axis(relaxed));  // taut: most of the sag is gone
  EXPECT_LT(along_gravity(taut), 0.25 * along_gravity(relaxed));
  EXPECT_LT(relaxed[1], 0.01 * 1.113e8);  // relaxed the Achilles carries little
}

void check_force_follows_the_lumped_zajac_model(const GastroRun& run) {
  const toml::table scene = scene_table();
  const double f0 = scene["muscle"]["max_isometric_force"].value<double>().value();
  const double pennation = scene["muscle"]["pennation_deg"].value<double>().value() * M_PI / 180.0;
  // the muscle's length: between the centroids of its end faces, now and at rest
  const InpMesh mesh = read_inp(mesh_path);
  const double end_time = run.displacements.rbegin()->first;
  const auto& u = run.displacements.rbegin()->second;
  auto centroid = [&](const std::string& set, bool moved) {
    Vec3 c{0, 0, 0};
    for (long id : mesh.sets.at(set))
      for (int d = 0; d < 3; ++d) c[d] += (mesh.nodes.at(id)[d] + (moved ? u.at(id)[d] : 0.0)) / mesh.sets.at(set).size();
    return c;
  };
  auto distance = [](const Vec3& a, const Vec3& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  };
  const double l_norm = distance(centroid("PROXIMAL", true), centroid("DISTAL", true)) /
                        distance(centroid("PROXIMAL", false), centroid("DISTAL", false));
  // isometric by now: fV(0) = 1, and below rest length no passive force
  const double expected = f0 * std::cos(pennation) *
                          (myofem::muscle::active_force_length(l_norm).value + myofem::muscle::passive_force_length(l_norm).value);
  const double force = run.rows.back()[1];
  std::printf("t = %.2f s: muscle length %.4f l0, Achilles force %.5g dyne, lumped Zajac %.5g dyne (%.2f%% of F0)\n",
              end_time, l_norm, force, expected, 100.0 * (force - expected) / f0);
  // within 2.5% of F0: the lumped model sees one length, the mesh's 72 fibers a
  // spread around it (the soft belly shears under 1e8 dyne; measured -1.6%)
  EXPECT_NEAR(force, expected, 0.025 * f0);
  EXPECT_LT(l_norm, 1.0);  // the tendons stretched: the fibers shortened
  EXPECT_NEAR(row_at(run, end_time - 0.3)[1], force, 0.005 * f0);  // and it has settled
}

/// The farthest any back (POSTERIOR) node gets from rest across the leg axis (x, y), cm.
double farthest_back_node(const GastroRun& run) {
  const InpMesh mesh = read_inp(mesh_path);
  double farthest = 0.0;
  for (const auto& [t, u] : run.displacements)
    for (long id : mesh.sets.at("POSTERIOR")) farthest = std::max(farthest, std::hypot(u.at(id)[0], u.at(id)[1]));
  return farthest;
}

/// The relaxed part of the clip (1.5 s) without the [[tendon]] group "fascia".
GastroRun simulated_without_fascia() {
  std::string text = myofem::testing::read_text(scene_path);
  const std::size_t name = text.find("name = \"fascia\"");
  const std::size_t begin = text.rfind("[[tendon]]", name);
  const std::size_t end = text.find("\n[", name);
  text.erase(begin, end - begin);
  for (std::size_t at; (at = text.find("\"../assets/")) != std::string::npos;)
    text.replace(at, 11, "\"" + std::string(MYOFEM_SOURCE_DIR) + "/assets/");
  text = std::regex_replace(text, std::regex("\nduration = [0-9.]+"), "\nduration = 1.5");
  const std::string scene = ::testing::TempDir() + "/human_gastrocnemius_no_fascia_" + std::to_string(::getpid()) + ".toml";
  std::ofstream(scene) << text;
  GastroRun r;
  const std::string nodes_csv = ::testing::TempDir() + "/human_gastrocnemius_no_fascia_nodes_" + std::to_string(::getpid()) + ".csv";
  const auto result = run_myofem("simulate '" + scene + "' --csv '" + ::testing::TempDir() +
                                     "/human_gastrocnemius_no_fascia_" + std::to_string(::getpid()) + ".csv' --displacements '" + nodes_csv + "'",
                                 ::testing::TempDir());
  EXPECT_EQ(result.exit_code, 0) << result.err;
  r.displacements = read_displacements(nodes_csv);
  return r;
}

void check_fascia_keeps_the_back_close(const GastroRun& run) {
  // across the leg axis; along it the muscle shortens freely
  const double farthest = farthest_back_node(run);
  std::printf("back nodes: at most %.3f cm from rest across the leg axis\n", farthest);
  EXPECT_GT(farthest, 0.3);   // it moves a little ...
  EXPECT_LT(farthest, 0.7);   // ... but not far: the ties' 0.5 cm slack and a little stretch
}

void check_never_enters_the_soleus(const GastroRun& run) {
  const toml::table scene = scene_table();
  const auto* collider = scene["collider"].as_array()->get(0)->as_table();
  const Vec3 centre = vec3(collider->get("center"));
  const Vec3 radii = vec3(collider->get("radii"));
  const InpMesh mesh = read_inp(mesh_path);
  // p inside: the ray from the centre meets the surface at p / r, |p|(1/r - 1) away,
  // an upper bound on the depth; p outside: |p|(1 - 1/r) bounds the distance from above
  double deepest = 0.0, closest = 1e9;
  for (const auto& [t, u] : run.displacements)
    for (const auto& [id, x] : mesh.nodes) {
      Vec3 p;
      double r2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        p[d] = x[d] + u.at(id)[d] - centre[d];
        r2 += p[d] * p[d] / (radii[d] * radii[d]);
      }
      const double r = std::sqrt(r2), length = std::sqrt(dot(p, p));
      if (r < 1.0) deepest = std::max(deepest, length * (1.0 / r - 1.0));
      else closest = std::min(closest, length * (1.0 - 1.0 / r));
    }
  double reported = 0.0;
  for (const auto& row : run.rows) reported = std::max(reported, row[6]);
  std::printf("soleus: deepest node %.4f cm (bound), myofem's deepest (nodes and surface) %.4f cm, "
              "closest outside %.4f cm\n", deepest, reported, closest);
  EXPECT_LT(deepest, contact_tolerance);
  EXPECT_LT(reported, contact_tolerance);
  // and it does rest on the soleus: some node comes within the margin (or enters)
  EXPECT_TRUE(deepest > 0.0 || closest < contact_tolerance);
}

}  // namespace

// one simulation of the clip for all its measures (each TEST runs in its own process)
TEST(HumanGastrocnemius, SagsPullsTautHeldByFasciaOutOfTheSoleus) {
  const GastroRun run = simulated();
  ASSERT_FALSE(run.rows.empty());
  ASSERT_FALSE(run.displacements.empty());
  {
    SCOPED_TRACE("sag and pull taut");
    check_sags_then_pulls_taut(run);
  }
  {
    SCOPED_TRACE("force against the lumped Zajac model");
    check_force_follows_the_lumped_zajac_model(run);
  }
  {
    SCOPED_TRACE("fascia");
    check_fascia_keeps_the_back_close(run);
  }
  {
    SCOPED_TRACE("soleus contact");
    check_never_enters_the_soleus(run);
  }
}

TEST(HumanGastrocnemius, WithoutTheFasciaTiesTheBackSagsFarther) {
  const GastroRun loose = simulated_without_fascia();
  ASSERT_FALSE(loose.displacements.empty());
  const double farthest = farthest_back_node(loose);
  std::printf("back nodes without the fascia ties (relaxed, 1.5 s): %.3f cm across the leg axis\n", farthest);
  EXPECT_GT(farthest, 2.0 * 0.7);  // twice the bound the ties keep
}
