// Contact through the real command: a soft block hanging from its top face is
// pulled down (gravity and a load on its bottom face) onto a plane, a sphere,
// a capsule, an ellipsoid and a mesh collider, in `static` and `simulate`;
// the nodes (and, in one case, an embedded surface's vertices) must stay out
// of the collider to within a stated tolerance, measured here with distances
// computed by this test (closed forms, a dense sampling for the ellipsoid).
//
// The tolerance. At equilibrium a point pressed with force f penetrates
// max(0, f / k - margin / 2) (contact/penalty_law.hpp), and no point carries
// more than the total load F on the block (weight + bottom load; the fixed
// top pulls up), so penetration < F / k = 0.023 cm. We assert the tighter
// of that and 1% of the element edge (0.5 cm): 0.005 cm, in statics and at
// every output of the dynamics (falling through a 0.05 cm gap onto it).
// Without the collider the bottom would sag 0.60 cm, far through it.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include <unistd.h>

#include "embed/surface_embedding.hpp"
#include "embed/surface_mesh.hpp"
#include "fem/box_mesh.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using myofem::testing::read_numeric_csv;
using myofem::testing::run_myofem;

namespace {

constexpr double stiffness = 1e6;   // dyne/cm per cm
constexpr double margin = 0.002;    // cm
constexpr double gap = 0.05;        // cm between the block's bottom (z = 0) and each collider
constexpr double node_load = 1000;  // dyne on each of the 21 bottom nodes
constexpr double weight = 2.0 * 980.0;  // 1 x 1 x 2 cm at 1 g/cm^3
constexpr double element_edge = 0.5;    // cm
const double tolerance = std::min((21 * node_load + weight) / stiffness, 0.01 * element_edge);

const char* block = R"([mesh]
generator = "box"
size = [1.0, 1.0, 2.0]
divisions = [2, 2, 2]
origin = [-0.5, -0.5, 0.0]
[material]
model = "linear"
youngs_modulus = 1e5
poisson_ratio = 0.3
density = 1.0
[gravity]
acceleration = [0.0, 0.0, -980.0]
[[fixed]]
nset = "ZMAX"
[[nodal_load]]
nset = "ZMIN"
force = [0.0, 0.0, -1000.0]
[damping]
mass = 40.0
[simulation]
duration = 0.1
output_interval = 0.01
rtol = 1e-4
atol = 1e-5
)";

std::string collider_keys() {
  return "stiffness = 1e6\nmargin = 0.002\ndamping = 300.0\n";
}

/// Writes a closed box surface [lower, upper] as an OBJ, each face an n x n
/// grid of outward quads (welded corners), for mesh colliders and skins.
void write_box_obj(const std::string& path, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, int n) {
  std::map<std::array<int, 3>, int> index;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 4>> quads;
  auto vertex = [&](std::array<int, 3> g) {
    const auto found = index.find(g);
    if (found != index.end()) return found->second;
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) p[k] = lower[k] + (upper[k] - lower[k]) * g[k] / n;
    vertices.push_back(p);
    return index[g] = static_cast<int>(vertices.size());
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto at = [&](int a, int b) {
            std::array<int, 3> g{};
            g[axis] = side * n, g[u] = a, g[v] = b;
            return vertex(g);
          };
          // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis
          if (side == 1) quads.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
          else quads.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
        }
    }
  std::ofstream out(path);
  for (const auto& p : vertices) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& q : quads) out << "f " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
}

/// Node positions x + u from a `static` CSV, rows in node order.
std::vector<Eigen::Vector3d> deformed_nodes(const std::string& csv) {
  std::string header;
  std::vector<Eigen::Vector3d> out;
  for (const auto& row : read_numeric_csv(csv, header))
    out.emplace_back(row[1] + row[4], row[2] + row[5], row[3] + row[6]);
  return out;
}

/// The distance to the ellipsoid surface by dense sampling (refined around the best).
double sampled_ellipsoid_distance(const Eigen::Vector3d& e, const Eigen::Vector3d& y) {
  auto point = [&](double t, double p) {
    return Eigen::Vector3d(e[0] * std::sin(t) * std::cos(p), e[1] * std::sin(t) * std::sin(p), e[2] * std::cos(t));
  };
  double best = 1e300, bt = 0, bp = 0, t0 = 0, t1 = M_PI, p0 = -M_PI, p1 = M_PI;
  for (int level = 0; level < 5; ++level) {
    const int n = level == 0 ? 200 : 30;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double t = t0 + (t1 - t0) * i / n, p = p0 + (p1 - p0) * j / n;
        const double d = (point(t, p) - y).norm();
        if (d < best) best = d, bt = t, bp = p;
      }
    const double dt = 2 * (t1 - t0) / n, dp = 2 * (p1 - p0) / n;
    t0 = bt - dt, t1 = bt + dt, p0 = bp - dp, p1 = bp + dp;
  }
  return best;
}

/// A collider as the test sees it: its scene table and an independent signed distance.
struct Case {
  std::string name;
  std::string table;
  std::function<double(const Eigen::Vector3d&)> distance;
};

std::vector<Case> cases(const fs::path& dir) {
  std::vector<Case> out;
  // a plane tilted 10 degrees about x, through (0, 0, -0.15): gap / cos 10 below the nearest corner
  {
    const Eigen::Vector3d n = Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d point(0, 0, -0.15);
    out.push_back({"plane",
                   "shape = \"plane\"\npoint = [0.0, 0.0, -0.15]\nnormal = [0.0, 0.0, 1.0]\nrotation = [1.0, 0.0, 0.0, 10.0]\n",
                   [=](const Eigen::Vector3d& x) { return n.dot(x - point); }});
  }
  out.push_back({"sphere", "shape = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0\ntranslation = [0.1, 0.0, -1.05]\n",
                 [](const Eigen::Vector3d& x) { return (x - Eigen::Vector3d(0.1, 0, -1.05)).norm() - 1.0; }});
  {
    // a horizontal capsule under the block, its axis along x turned 30 degrees about z
    const Eigen::Vector3d axis = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d centre(0, 0, -gap - 0.4);
    out.push_back({"capsule",
                   "shape = \"capsule\"\na = [-2.0, 0.0, -0.45]\nb = [2.0, 0.0, -0.45]\nradius = 0.4\n"
                   "rotation = [0.0, 0.0, 1.0, 30.0]\n",
                   [=](const Eigen::Vector3d& x) {
                     const double t = std::clamp((x - centre).dot(axis), -2.0, 2.0);
                     return (x - (centre + t * axis)).norm() - 0.4;
                   }});
  }
  {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d radii(1.5, 1.0, 0.6), centre(0, 0, -gap - 0.6);
    out.push_back({"ellipsoid",
                   "shape = \"ellipsoid\"\ncenter = [0.0, 0.0, -0.65]\nradii = [1.5, 1.0, 0.6]\nrotation = [0.0, 0.0, 1.0, 45.0]\n",
                   [=](const Eigen::Vector3d& x) {
                     const Eigen::Vector3d y = r.transpose() * (x - centre);
                     const double d = sampled_ellipsoid_distance(radii, y);
                     return y.cwiseQuotient(radii).squaredNorm() < 1 ? -d : d;
                   }});
  }
  {
    // a unit cube file, scaled to 3 cm, turned 20 degrees about z, its top at z = -gap
    write_box_obj((dir / "cube.obj").string(), Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5), 2);
    const Eigen::Matrix3d r = Eigen::AngleAxisd(M_PI / 9, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d centre(0, 0, -gap - 1.5);
    out.push_back({"mesh",
                   "shape = \"mesh\"\nfile = \"cube.obj\"\nscale = 3.0\nrotation = [0.0, 0.0, 1.0, 20.0]\n"
                   "translation = [0.0, 0.0, -1.55]\n",
                   [=](const Eigen::Vector3d& x) {
                     const Eigen::Vector3d q = (r.transpose() * (x - centre)).cwiseAbs() - Eigen::Vector3d::Constant(1.5);
                     return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
                   }});
  }
  return out;
}

class Contact : public ::testing::Test {
 protected:
  void SetUp() override {
    // per test and per process: other checkouts may run this suite in the same /tmp at once
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    m_dir = fs::path(::testing::TempDir()) / ("contact_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(m_dir / name) << text;
    return (m_dir / name).string();
  }
  void TearDown() override { fs::remove_all(m_dir); }
  fs::path m_dir;
};

}  // namespace

TEST_F(Contact, BlockPressedOntoEachColliderStaysOutOfItInStatics) {
  for (const auto& c : cases(m_dir)) {
    const std::string scene =
        write(c.name + ".toml", std::string(block) + "[[collider]]\nname = \"" + c.name + "\"\n" + c.table + collider_keys());
    const std::string csv = (m_dir / (c.name + ".csv")).string();
    const auto r = run_myofem("static '" + scene + "' --csv '" + csv + "'", m_dir.string());
    ASSERT_EQ(r.exit_code, 0) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find("contact '" + c.name + "': deepest penetration"), std::string::npos) << r.err;
    double deepest = 0, closest = 1e300;
    for (const auto& x : deformed_nodes(csv)) {
      const double d = c.distance(x);
      deepest = std::max(deepest, -d);
      closest = std::min(closest, d);
    }
    std::printf("static  %-9s deepest node penetration %.3e cm (tolerance %.3e), closest %.3e cm\n", c.name.c_str(),
                deepest, tolerance, closest);
    EXPECT_LT(deepest, tolerance) << c.name;
    EXPECT_LT(closest, margin) << c.name << ": the block never reached the collider";
    // the command's own measure (also the penetration_cm column of simulate) agrees
    const std::string key = "contact '" + c.name + "': deepest penetration ";
    const auto at = r.err.find(key);
    ASSERT_NE(at, std::string::npos) << r.err;
    EXPECT_NEAR(std::stod(r.err.substr(at + key.size())), deepest, 1e-9 + 1e-6 * deepest) << r.err;
  }
}

/// One collider per test, so ctest runs the dynamics side by side.
class ContactDynamics : public Contact, public ::testing::WithParamInterface<std::string> {};

TEST_P(ContactDynamics, BlockFallingOntoTheColliderStaysOutOfIt) {
  const auto all = cases(m_dir);
  const auto c = *std::find_if(all.begin(), all.end(), [&](const Case& k) { return k.name == GetParam(); });
  const std::string scene =
      write(c.name + ".toml", std::string(block) + "[[collider]]\nname = \"" + c.name + "\"\n" + c.table + collider_keys());
  const std::string csv = (m_dir / (c.name + "_sim.csv")).string();
  const auto r = run_myofem("simulate '" + scene + "' --csv '" + csv + "' --nset ZMIN", m_dir.string());
  ASSERT_EQ(r.exit_code, 0) << c.name << ": " << r.err;
  std::string header;
  const auto rows = read_numeric_csv(csv, header);
  ASSERT_EQ(header, "time_s,force_dyn,activation,ux,uy,uz,penetration_cm");
  ASSERT_EQ(rows.size(), 11u);
  double deepest = 0;
  for (const auto& row : rows) deepest = std::max(deepest, row[6]);
  std::printf("dynamic %-9s deepest penetration over the run %.3e cm (tolerance %.3e), bottom sank %.4f cm\n",
              c.name.c_str(), deepest, tolerance, -rows.back()[5]);
  EXPECT_LT(deepest, tolerance) << c.name;
  // it did fall onto the collider: the bottom sank past the gap (it would sag 0.60 cm freely)
  EXPECT_GT(-rows.back()[5], 0.5 * gap) << c.name;
  EXPECT_LT(-rows.back()[5], 0.3) << c.name;
  EXPECT_EQ(rows.front()[6], 0.0);  // it starts clear of the collider
  // (the penetration_cm column is the measure `static` prints, checked
  // against this test's own distances in the statics test)
}

INSTANTIATE_TEST_SUITE_P(EachCollider, ContactDynamics,
                         ::testing::Values("plane", "sphere", "capsule", "ellipsoid", "mesh"));

TEST_F(Contact, EmbeddedSurfaceVerticesStayOutOfTheCollider) {
  // a skin 0.03 cm below the block's bottom face (within the embedding
  // tolerance): its vertices reach the plane before any node does
  const Eigen::Vector3d lower(-0.45, -0.45, -0.03), upper(0.45, 0.45, 1.9);
  write_box_obj((m_dir / "skin.obj").string(), lower, upper, 4);
  const std::string skin = "[[surface]]\nname = \"skin\"\nfile = \"skin.obj\"\n";
  const std::string plane = "[[collider]]\nshape = \"plane\"\npoint = [0.0, 0.0, -0.05]\nnormal = [0.0, 0.0, 1.0]\n" +
                            collider_keys();
  const std::string with_skin = write("with_skin.toml", std::string(block) + skin + plane + "surfaces = [\"skin\"]\n");
  const std::string nodes_only = write("nodes_only.toml", std::string(block) + skin + plane);

  const auto mesh = myofem::fem::generate_box(Eigen::Vector3d(1, 1, 2), Eigen::Vector3i(2, 2, 2), Eigen::Vector3d(-0.5, -0.5, 0));
  const auto surface = myofem::embed::load_surface((m_dir / "skin.obj").string());
  const auto embedding = myofem::embed::SurfaceEmbedding::embed(mesh, surface, 0.05, "skin");
  std::string log;
  auto deepest = [&](const std::string& scene, double& node_depth) {
    const std::string csv = scene + ".csv";
    const auto r = run_myofem("static '" + scene + "' --csv '" + csv + "'", m_dir.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    log = r.err;
    const auto nodes = deformed_nodes(csv);
    myofem::embed::SurfaceEmbedding::Positions x(nodes.size(), 3);
    node_depth = -1e300;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      x.row(n) = nodes[n].transpose();
      node_depth = std::max(node_depth, -(nodes[n].z() + gap));
    }
    const auto vertices = embedding.deform(x);
    return -(vertices.col(2).minCoeff() + gap);
  };
  double node_depth = 0;
  const double vertex_depth = deepest(with_skin, node_depth);
  std::printf("skin on a plane: deepest vertex penetration %.3e cm (tolerance %.3e); nodes %.3e cm\n", vertex_depth,
              tolerance, node_depth);
  EXPECT_LT(vertex_depth, tolerance);
  EXPECT_GT(vertex_depth, -margin);  // touching
  EXPECT_LT(node_depth, -0.02);      // the nodes are held off by the skin
  // the command's own measure of the vertices agrees with this test's
  const std::string key = "cm (nodes), ";
  ASSERT_NE(log.find(key), std::string::npos) << log;
  EXPECT_NEAR(std::stod(log.substr(log.find(key) + key.size())), vertex_depth, 1e-9) << log;
  // in dynamics too, at every output
  const std::string csv = (m_dir / "skin_sim.csv").string();
  const auto r = run_myofem("simulate '" + with_skin + "' --csv '" + csv + "'", m_dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  double deepest_dynamic = 0;
  for (const auto& row : read_numeric_csv(csv, header)) deepest_dynamic = std::max(deepest_dynamic, row.back());
  std::printf("skin on a plane, dynamics: deepest penetration %.3e cm\n", deepest_dynamic);
  EXPECT_LT(deepest_dynamic, tolerance);
  // with nodes only, the skin sinks in by about its 0.03 cm overhang
  const double unprotected = deepest(nodes_only, node_depth);
  EXPECT_GT(unprotected, 0.02);
  EXPECT_LT(node_depth, tolerance);
}

TEST_F(Contact, InfoListsTheColliders) {
  write_box_obj((m_dir / "cube.obj").string(), Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5), 1);
  write_box_obj((m_dir / "skin.obj").string(), Eigen::Vector3d(-0.4, -0.4, 0.1), Eigen::Vector3d(0.4, 0.4, 1.9), 1);
  const std::string scene = write("info.toml", std::string(block) +
      "[[surface]]\nname = \"skin\"\nfile = \"skin.obj\"\nembedded = true\n"
      "[[collider]]\nname = \"floor\"\nshape = \"plane\"\npoint = [0.0, 0.0, -1.0]\nnormal = [0.0, 0.0, 1.0]\nstiffness = 1e5\n"
      "[[collider]]\nshape = \"mesh\"\nfile = \"cube.obj\"\nstiffness = 1e5\nnset = \"ZMIN\"\nsurfaces = [\"skin\"]\n");
  const auto r = run_myofem("info '" + scene + "'", m_dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"name\": \"floor\", \"shape\": \"plane\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"shape\": \"mesh\", \"triangles\": 12"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"nodes\": 21, \"surfaces\": [\"skin\"]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"nodes\": 81, \"surfaces\": []"), std::string::npos) << r.out;
}

TEST_F(Contact, BadCollidersExitTwoWithTheirLine) {
  write_box_obj((m_dir / "cube.obj").string(), Eigen::Vector3d::Constant(-0.5), Eigen::Vector3d::Constant(0.5), 1);
  {
    // a cube with one face missing
    std::ofstream out(m_dir / "open.obj");
    out << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n";
  }
  const int line = 26;  // the collider's first key, after the block's 25 lines
  struct Bad {
    std::string keys, words;
    int line;
  };
  const std::vector<Bad> bad = {
      {"shape = \"cone\"\nstiffness = 1e5\n", "unknown shape 'cone'", line},
      {"shape = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 0.0\nstiffness = 1e5\n", "radius: must be > 0", line + 2},
      {"shape = \"capsule\"\na = [0.0, 0.0, 0.0]\nb = [0.0, 0.0, 0.0]\nradius = 1.0\nstiffness = 1e5\n", "degenerate capsule", line + 2},
      {"shape = \"plane\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 0.0]\nstiffness = 1e5\n", "normal: must not be zero", line + 2},
      {"shape = \"ellipsoid\"\ncenter = [0.0, 0.0, 0.0]\nradii = [1.0, -1.0, 1.0]\nstiffness = 1e5\n", "radii", line + 2},
      {"shape = \"mesh\"\nfile = \"open.obj\"\nstiffness = 1e5\n", "not closed", line + 1},
      {"shape = \"mesh\"\nfile = \"missing.obj\"\nstiffness = 1e5\n", "does not exist", line + 1},
      {"shape = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0\nstiffness = 1e5\nnset = \"NOPE\"\n", "unknown node set 'NOPE'", line + 4},
      {"shape = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0\nstiffness = 1e5\nsurfaces = [\"skin\"]\n", "unknown surface 'skin'", line + 4},
      {"shape = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0\nstiffness = -1.0\n", "stiffness: must be > 0", line + 3},
      {"shape = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0\nstiffness = 1e5\nmargin = -0.1\n", "margin: must be >= 0", line + 4},
      {"shape = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nradius = 1.0\nstiffness = 1e5\nrotation = [0.0, 0.0, 0.0, 30.0]\n", "axis must not be zero", line + 4},
      {"shape = \"plane\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\nradius = 2.0\nstiffness = 1e5\n", "unknown key 'radius'", line + 3},
      {"shape = \"sphere\"\ncenter = [0.0, 0.0, 0.0]\nstiffness = 1e5\n", "radius: missing", line - 1},
  };
  for (const auto& b : bad) {
    const std::string scene = write("bad.toml", std::string(block) + "[[collider]]\n" + b.keys);
    const auto r = run_myofem("info '" + scene + "'", m_dir.string());
    EXPECT_EQ(r.exit_code, 2) << b.keys << r.err;
    EXPECT_EQ(r.err.find("error: " + scene + ":" + std::to_string(b.line) + ": "), 0u) << b.keys << "\n" << r.err;
    EXPECT_NE(r.err.find(b.words), std::string::npos) << b.keys << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST_F(Contact, SurfaceNamesAreUniqueAndOnlyEmbeddedSurfacesCollide) {
  write_box_obj((m_dir / "skin.obj").string(), Eigen::Vector3d(-0.4, -0.4, 0.1), Eigen::Vector3d(0.4, 0.4, 1.9), 1);
  const std::string prop = "[[surface]]\nname = \"prop\"\nfile = \"skin.obj\"\nembedded = false\n";  // lines 25-28
  const std::string sphere = "[[collider]]\nshape = \"sphere\"\ncenter = [0.0, 0.0, -2.0]\nradius = 1.0\nstiffness = 1e5\n";
  struct Bad {
    std::string text, words;
    int line;
  };
  const std::vector<Bad> bad = {
      {prop + "[[surface]]\nname = \"prop\"\nfile = \"skin.obj\"\n", "already named 'prop'", 30},
      {prop + sphere + "surfaces = [\"prop\"]\n", "is not embedded", 34},
      {prop + sphere + "surfaces = \"prop\"\n", "array of [[surface]] names", 34},
  };
  for (const auto& b : bad) {
    const std::string scene = write("bad.toml", std::string(block) + b.text);
    const auto r = run_myofem("info '" + scene + "'", m_dir.string());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.find("error: " + scene + ":" + std::to_string(b.line) + ": "), 0u) << r.err;
    EXPECT_NE(r.err.find(b.words), std::string::npos) << r.err;
  }
}
