// A tapered muscle through the real command: the frog's 6 cm and paper's
// soft tissue (E = 1000 dyne/cm^2), 2 x 2 bricks in cross-section narrowing
// linearly to half the width (a quarter of the area) at the top, held by
// tendons at both end faces and fully active at rest length. With the series
// split (the default) it reaches equilibrium without inverting an element,
// every fiber segment at nearly one stretch, and the clamp tendon pulls the
// lumped Zajac force F0 cos(alpha) (fL + fPE) at the mean fiber stretch.
// Measured: smallest det J / det J0 0.929, segment stretch 0.970 .. 1.000,
// clamp force within 0.01% of F0 of the lumped value. The per-segment
// cross_section split (not asserted on) lets the wide base stretch the
// narrow top on the same scene: `static` ends with inverted elements
// (det J / det J0 -2.47), segment stretch 0.60 .. 1.60, and tension-length
// finds no equilibrium at rest length (Newton fails, exit 1).

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <filesystem>
#include <fstream>

#include "fem/element_geometry.hpp"
#include "fem/hex20.hpp"
#include "fem/quadrature.hpp"
#include "muscle/fiber_bundle.hpp"
#include "muscle/zajac_curves.hpp"
#include "../muscle/tapered_mesh.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using namespace myofem;

namespace {

constexpr double f0 = 2.77e5;          // dyne, the frog's
constexpr double pennation_deg = 10.0;

const Eigen::Vector3d size{2.0, 2.0, 6.0};
const Eigen::Vector3i divisions{2, 2, 4};
constexpr double end_scale = 0.5;

std::string scene_text() {
  return R"([mesh]
file = "tapered.inp"

[material]
model = "linear"
youngs_modulus = 1000.0
poisson_ratio = 0.49
density = 1.04

[muscle]
max_isometric_force = 2.77e5
pennation_deg = 10.0
activation = [[0.0, 1.0]]

[[tendon]]
name = "bone"
nset = "ZMIN"
direction = [0.0, 0.0, -1.0]
rest_length = 0.5

[[tendon]]
name = "clamp"
nset = "ZMAX"
direction = [0.0, 0.0, 1.0]
rest_length = 0.5
measure = true
)";
}

class TaperedMuscle : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::path(::testing::TempDir()) / ("tapered_" + std::to_string(::getpid()));
    fs::create_directories(m_dir);
    std::ofstream inp(m_dir / "tapered.inp");
    myofem::testing::write_inp(m_mesh, inp);
    std::ofstream(m_dir / "tapered.toml") << scene_text();
  }
  void TearDown() override { fs::remove_all(m_dir); }

  std::string path(const std::string& name) const { return (m_dir / name).string(); }

  const fem::Mesh m_mesh = myofem::testing::tapered_box(size, divisions, end_scale);
  fs::path m_dir;
};

/// Positions x + u, rows in node order, from a `static` CSV.
Eigen::MatrixXd static_positions(const std::string& csv, int num_nodes) {
  std::string header;
  const auto rows = myofem::testing::read_numeric_csv(csv, header);
  EXPECT_EQ(header, "node,x,y,z,ux,uy,uz");
  EXPECT_EQ(static_cast<int>(rows.size()), num_nodes);
  Eigen::MatrixXd x(num_nodes, 3);
  for (int n = 0; n < num_nodes && n < static_cast<int>(rows.size()); ++n)
    for (int d = 0; d < 3; ++d) x(n, d) = rows[n][1 + d] + rows[n][4 + d];
  return x;
}

/// The smallest det(deformed J) / det(rest J) over the elements' Gauss points and corners.
double smallest_volume_ratio(const fem::Mesh& mesh, const Eigen::MatrixXd& x) {
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : fem::gauss_hex(3)) points.push_back(p.xi);
  for (int k = 0; k < 8; ++k)
    points.emplace_back(fem::hex20::natural_coords[k][0], fem::hex20::natural_coords[k][1], fem::hex20::natural_coords[k][2]);
  double smallest = 1e300;
  for (int e = 0; e < mesh.num_elements(); ++e) {
    const fem::hex20::NodeCoords rest = mesh.element_coords(e);
    fem::hex20::NodeCoords moved;
    for (int k = 0; k < fem::hex20::num_nodes; ++k) moved.row(k) = x.row(mesh.elements(e, k));
    for (const auto& xi : points) {
      fem::hex20::ShapeGradients g;
      fem::hex20::shape_gradients(xi, g);
      smallest = std::min(smallest, fem::isoparametric_jacobian(moved, g).determinant() /
                                        fem::isoparametric_jacobian(rest, g).determinant());
    }
  }
  return smallest;
}

}  // namespace

TEST_F(TaperedMuscle, SeriesSplitHoldsAndPullsTheLumpedZajacForce) {
  // equilibrium: no element inverted, every fiber segment near one stretch
  const auto s = myofem::testing::run_myofem("static '" + path("tapered.toml") + "' --csv '" + path("static.csv") + "'", m_dir.string());
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const Eigen::MatrixXd x = static_positions(path("static.csv"), m_mesh.num_nodes());
  const double volume_ratio = smallest_volume_ratio(m_mesh, x);
  std::vector<int> all(m_mesh.num_elements());
  for (int e = 0; e < m_mesh.num_elements(); ++e) all[e] = e;
  double shortest = 1e300, longest = 0.0;
  for (const auto& f : muscle::make_edge_fibers(m_mesh, all, 2, f0, muscle::ForceSplit::series, 0.0)) {
    const double stretch = (x.row(f.node_b) - x.row(f.node_a)).norm() / f.rest_length;
    shortest = std::min(shortest, stretch);
    longest = std::max(longest, stretch);
  }
  std::printf("tapered, series split: smallest det J / det J0 %.4f; fiber segment stretch %.4f .. %.4f\n", volume_ratio,
              shortest, longest);
  EXPECT_GT(volume_ratio, 0.8);
  EXPECT_GT(shortest, 0.95);
  EXPECT_LT(longest, 1.02);

  // the clamp's pull at rest length against the lumped Zajac model
  const auto t = myofem::testing::run_myofem("experiment tension-length '" + path("tapered.toml") + "' --lengths 2 --csv '" +
                                path("tl.csv") + "'",
                            m_dir.string());
  ASSERT_EQ(t.exit_code, 0) << t.err;
  std::string header;
  const auto rows = myofem::testing::read_numeric_csv(path("tl.csv"), header);
  const std::vector<double>* rest = nullptr;
  for (const auto& row : rows)
    if (std::abs(row[0] - 1.0) < 1e-12) rest = &row;
  ASSERT_NE(rest, nullptr);
  const double stretch = (*rest)[2], force = (*rest)[4];
  const double lumped = f0 * std::cos(pennation_deg * M_PI / 180.0) *
                        (muscle::active_force_length(stretch).value + muscle::passive_force_length(stretch).value);
  std::printf("tapered, series split: mean fiber stretch %.5f, clamp force %.6g dyne, lumped Zajac %.6g dyne (%+.3f%% of F0)\n",
              stretch, force, lumped, 100.0 * (force - lumped) / f0);
  // within 1% of F0: the lumped model sees one stretch, the mesh a spread of
  // them (the slanted outer fibers sit at a slightly other length than the
  // centre line) and a little elastic stress
  EXPECT_NEAR(force, lumped, 0.01 * f0);
}
