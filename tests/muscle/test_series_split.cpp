// The series force split: one F0 per chain of fiber segments in series.
// References: on a prismatic box the former per-segment cross-section split
// (each segment F0 x its served area / PCSA); on a linearly tapered box the
// analytic geometry (chain lines fixed by the box's grid, their slant, the
// 1 : 2 : 4 volumes a corner, edge and centre line serve) and statics: the
// chains' axial force summed over every cross-section is F0. Chains are
// identified here by their grid line in the untapered box, not by the code
// under test. Irregular meshes (a randomly perturbed box, the gastrocnemius
// asset, a mesh whose fibers branch) must give positive, finite forces.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "fem/box_mesh.hpp"
#include "fem/inp_reader.hpp"
#include "muscle/fiber_bundle.hpp"
#include "muscle/series_chains.hpp"
#include "all_elements.hpp"
#include "tapered_mesh.hpp"

using namespace myofem;
using myofem::testing::all_elements;

namespace {

/// cos of the angle between a fiber and z, and its lower end's z
double cos_to_z(const fem::Mesh& mesh, const muscle::Fiber& f) {
  return std::abs(mesh.nodes(f.node_b, 2) - mesh.nodes(f.node_a, 2)) / f.rest_length;
}
double lower_z(const fem::Mesh& mesh, const muscle::Fiber& f) {
  return std::min(mesh.nodes(f.node_a, 2), mesh.nodes(f.node_b, 2));
}

/// The axial force sum_fibers F0 cos(theta) of each layer of segments (keyed by its lower z, in 1e-6 cm).
std::map<long, double> layer_axial_force(const fem::Mesh& mesh, const std::vector<muscle::Fiber>& fibers) {
  std::map<long, double> layers;
  for (const auto& f : fibers) layers[std::lround(1e6 * lower_z(mesh, f))] += f.max_force * cos_to_z(mesh, f);
  return layers;
}

/// A fiber's grid line in the box before tapering or perturbing: its
/// reference node's (x, y) on the box grid (node rows are x fastest, then y).
long grid_line(const fem::Mesh& box, const muscle::Fiber& f) {
  return std::lround(1e6 * box.nodes(f.node_a, 0)) * 1000003L + std::lround(1e6 * box.nodes(f.node_a, 1));
}

const Eigen::Vector3d size{2.0, 2.0, 6.0};
const Eigen::Vector3i divisions{2, 2, 4};
constexpr double f0 = 2.77e5;  // dyne, the frog's

}  // namespace

TEST(SeriesChains, PathsSplitAtBranchesAndCloseLoops) {
  // a path given out of order and in mixed orientation is one chain
  EXPECT_EQ(muscle::series_chains({{2, 3}, {1, 0}, {1, 2}}), (std::vector<int>{0, 0, 0}));
  // two parallel paths
  EXPECT_EQ(muscle::series_chains({{0, 1}, {10, 11}, {1, 2}, {11, 12}}), (std::vector<int>{0, 1, 0, 1}));
  // a Y: node 1 joins three segments, so each arm is its own chain; the stem continues through node 4
  EXPECT_EQ(muscle::series_chains({{4, 1}, {1, 2}, {1, 3}, {5, 4}}), (std::vector<int>{0, 1, 2, 0}));
  // a closed loop is one chain
  EXPECT_EQ(muscle::series_chains({{0, 1}, {1, 2}, {2, 0}}), (std::vector<int>{0, 0, 0}));
  EXPECT_TRUE(muscle::series_chains({}).empty());
}

TEST(SeriesSplit, EqualsTheCrossSectionSplitOnAPrismaticBox) {
  for (double fiber_length : {0.0, 4.5}) {
    const fem::Mesh mesh = fem::generate_box(size, divisions);
    const auto series = muscle::make_edge_fibers(mesh, all_elements(mesh), 2, f0, muscle::ForceSplit::series, fiber_length);
    const auto local = muscle::make_edge_fibers(mesh, all_elements(mesh), 2, f0, muscle::ForceSplit::cross_section, fiber_length);
    ASSERT_EQ(series.size(), local.size());
    ASSERT_EQ(series.size(), 9u * 4 * 2);
    for (std::size_t i = 0; i < series.size(); ++i) {
      EXPECT_EQ(series[i].node_a, local[i].node_a);
      EXPECT_EQ(series[i].node_b, local[i].node_b);
      EXPECT_DOUBLE_EQ(series[i].rest_length, local[i].rest_length);
      EXPECT_NEAR(series[i].max_force, local[i].max_force, 1e-12 * f0) << i;
    }
  }
  // the frog (1 x 1 x 4 bricks): F0 / 4 on each of the four lines
  const fem::Mesh frog = fem::generate_box({1.0, 1.0, 6.0}, {1, 1, 4});
  for (const auto& f : muscle::make_edge_fibers(frog, all_elements(frog), 2, f0, muscle::ForceSplit::series, 0.0))
    EXPECT_NEAR(f.max_force, f0 / 4, 1e-9);
}

TEST(SeriesSplit, TaperedBoxChainsCarryOneForceAndEveryCutSumsToF0) {
  const fem::Mesh box = fem::generate_box(size, divisions, {-0.5 * size.x(), -0.5 * size.y(), 0.0});
  const fem::Mesh mesh = myofem::testing::tapered_box(size, divisions, 0.5);
  const auto fibers = muscle::make_edge_fibers(mesh, all_elements(mesh), 2, f0, muscle::ForceSplit::series, 0.0);
  ASSERT_EQ(fibers.size(), 9u * 4 * 2);

  std::map<long, std::vector<const muscle::Fiber*>> lines;
  for (const auto& f : fibers) lines[grid_line(box, f)].push_back(&f);
  ASSERT_EQ(lines.size(), 9u);
  std::map<long, double> line_force;
  for (const auto& [line, members] : lines) {
    ASSERT_EQ(members.size(), 8u);
    for (const auto* f : members) EXPECT_NEAR(f->max_force, members.front()->max_force, 1e-12 * f0) << line;
    line_force[line] = members.front()->max_force;
  }
  // chain F0 ~ served volume / rest length: a corner line serves 1/4 of a
  // brick column, an edge line 2/4, the centre line 4/4; each line's length
  // is 6 cm / cos(its slant), the centre's 6 cm
  auto line_of = [&](double x, double y) {
    return std::lround(1e6 * x) * 1000003L + std::lround(1e6 * y);
  };
  auto slant_length = [&](double x, double y) { return std::hypot(6.0, 0.5 * std::hypot(x, y)); };
  const double centre = line_force.at(line_of(0, 0));
  EXPECT_NEAR(line_force.at(line_of(1, 1)) / centre, 0.25 * 6.0 / slant_length(1, 1), 1e-12);
  EXPECT_NEAR(line_force.at(line_of(-1, 0)) / centre, 0.5 * 6.0 / slant_length(1, 0), 1e-12);

  // every cross-section (a layer of segments) pulls F0 along the muscle
  const auto layers = layer_axial_force(mesh, fibers);
  ASSERT_EQ(layers.size(), 8u);
  for (const auto& [z, force] : layers) EXPECT_NEAR(force, f0, 1e-12 * f0) << "layer at z = " << 1e-6 * z;

  // the per-segment split (the old default) gives one chain's segments forces
  // in proportion to the local cross-section: 4 : 1 between the ends here
  const auto local = muscle::make_edge_fibers(mesh, all_elements(mesh), 2, f0, muscle::ForceSplit::cross_section, 0.0);
  double weakest = 1e300, strongest = 0.0;
  for (const auto& f : local)
    if (grid_line(box, f) == line_of(0, 0)) {
      weakest = std::min(weakest, f.max_force);
      strongest = std::max(strongest, f.max_force);
    }
  std::printf("tapered 1 : 0.5, centre line: series F0 %.6g dyne; cross_section F0 from %.6g to %.6g dyne\n", centre,
              weakest, strongest);
  EXPECT_GT(strongest / weakest, 2.5);
}

TEST(SeriesSplit, PerturbedBoxGivesPositiveForcesThatSumToF0) {
  const fem::Mesh box = fem::generate_box(size, divisions, {-0.5 * size.x(), -0.5 * size.y(), 0.0});
  fem::Mesh mesh = box;
  std::mt19937 random(20261214);
  std::uniform_real_distribution<double> jitter(-0.08, 0.08);  // cm, against 1 cm x 1.5 cm bricks
  for (int n = 0; n < mesh.num_nodes(); ++n)
    for (int d = 0; d < 3; ++d) mesh.nodes(n, d) += jitter(random);
  const auto fibers = muscle::make_edge_fibers(mesh, all_elements(mesh), 2, f0, muscle::ForceSplit::series, 0.0);
  ASSERT_EQ(fibers.size(), 9u * 4 * 2);
  std::map<long, std::vector<const muscle::Fiber*>> lines;
  for (const auto& f : fibers) {
    EXPECT_TRUE(std::isfinite(f.max_force) && f.max_force > 0.0);
    lines[grid_line(box, f)].push_back(&f);
  }
  ASSERT_EQ(lines.size(), 9u);
  for (const auto& [line, members] : lines)
    for (const auto* f : members) EXPECT_NEAR(f->max_force, members.front()->max_force, 1e-12 * f0) << line;
  // the chains bend a little, so a cut is F0 only to within the bending's
  // cos(theta) and the jitter of the line of action: within 1% for 0.16 cm
  // of jitter over 0.75 cm segments (layers: lines sorted along z)
  std::map<int, double> cut;
  for (const auto& [line, members] : lines) {
    std::vector<const muscle::Fiber*> sorted = members;
    std::sort(sorted.begin(), sorted.end(), [&](auto* a, auto* b) { return lower_z(box, *a) < lower_z(box, *b); });
    for (std::size_t k = 0; k < sorted.size(); ++k) cut[static_cast<int>(k)] += sorted[k]->max_force * cos_to_z(mesh, *sorted[k]);
  }
  for (const auto& [k, force] : cut) {
    std::printf("perturbed box layer %d: sum F0 cos(theta) = %.6g F0\n", k, force / f0);
    EXPECT_NEAR(force, f0, 0.01 * f0) << "layer " << k;
  }
}

TEST(SeriesSplit, GastrocnemiusAssetMesh) {
  const fem::Mesh mesh = fem::read_inp(std::string(MYOFEM_SOURCE_DIR) + "/assets/human_gastrocnemius.inp");
  const double force = 1.113e8;
  const auto fibers = muscle::make_edge_fibers(mesh, all_elements(mesh), 2, force, muscle::ForceSplit::series, 0.0);
  ASSERT_EQ(fibers.size(), 9u * 4 * 2);  // 2 x 2 x 4 bricks: 9 lines of 8 segments
  for (const auto& f : fibers) EXPECT_TRUE(std::isfinite(f.max_force) && f.max_force > 0.0);
  const auto layers = layer_axial_force(mesh, fibers);
  ASSERT_EQ(layers.size(), 8u);  // its end faces and node layers are planes z = const
  for (const auto& [z, sum] : layers) {
    std::printf("gastrocnemius layer at z = %.3f cm: sum F0 cos(theta) = %.6g F0\n", 1e-6 * z, sum / force);
    EXPECT_NEAR(sum, force, 0.01 * force) << "layer at z = " << 1e-6 * z;
  }
  // for the record: how far the per-segment split's forces lie from these
  const auto local = muscle::make_edge_fibers(mesh, all_elements(mesh), 2, force, muscle::ForceSplit::cross_section, 0.0);
  ASSERT_EQ(local.size(), fibers.size());
  double lowest = 1e300, highest = 0.0;
  for (std::size_t i = 0; i < fibers.size(); ++i) {
    lowest = std::min(lowest, local[i].max_force / fibers[i].max_force);
    highest = std::max(highest, local[i].max_force / fibers[i].max_force);
  }
  std::printf("gastrocnemius: cross_section F0 / series F0 per fiber from %.4f to %.4f\n", lowest, highest);
}

TEST(SeriesSplit, BranchingFibersOnAMixedOrientationMesh) {
  // three bricks: A (bottom left) and D (above A) with fibers along z, B
  // (bottom right, beside A) renumbered so that its zeta runs along x. The
  // top corners of A's shared face end one fiber of A, start one of D and
  // one of B: three segments meet there, a branch
  fem::Mesh mesh = fem::generate_box({2.0, 1.0, 2.0}, {2, 1, 2});
  const int a = 0, b = 1, d = 2;  // elements x fastest, then y, then z
  Eigen::Matrix<int, 1, fem::hex20::num_nodes> rotated;
  for (int k = 0; k < fem::hex20::num_nodes; ++k) {
    // new (xi, eta, zeta) = old (eta, zeta, xi): a cyclic permutation keeps the orientation
    const auto& c = fem::hex20::natural_coords[k];
    for (int m = 0; m < fem::hex20::num_nodes; ++m) {
      const auto& o = fem::hex20::natural_coords[m];
      if (o[1] == c[0] && o[2] == c[1] && o[0] == c[2]) rotated[k] = mesh.elements(b, m);
    }
  }
  mesh.elements.row(b) = rotated;
  const auto fibers = muscle::make_edge_fibers(mesh, {a, b, d}, 2, f0, muscle::ForceSplit::series, 0.0);
  ASSERT_EQ(fibers.size(), 3u * 8);
  int along_x = 0;
  for (const auto& f : fibers) {
    EXPECT_TRUE(std::isfinite(f.max_force) && f.max_force > 0.0);
    EXPECT_LT(f.max_force, f0);
    if (std::abs(mesh.nodes(f.node_b, 0) - mesh.nodes(f.node_a, 0)) > 0.1) ++along_x;
  }
  EXPECT_EQ(along_x, 8);  // B's fibers run along x
}
