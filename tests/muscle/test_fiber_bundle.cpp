// Fiber layout and force split on the paper's frog mesh: 8 fibers per brick
// along the longitudinal edges (32 in all); the cross-section split gives
// F0 / 4 to each of the four parallel fibers so the muscle pulls F0 at rest;
// the paper's split gives F0 / 32 = 8656.2 dyne each. Shared edges of a
// multi-brick cross-section are one fiber serving all adjacent bricks.

#include <gtest/gtest.h>

#include "fem/box_mesh.hpp"
#include "muscle/fiber_bundle.hpp"

#include <array>
#include <cmath>
#include <map>

#include "all_elements.hpp"

using namespace myofem;
using myofem::testing::all_elements;

TEST(FiberBundle, FrogLayoutAndCrossSectionSplit) {
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 6.0}, {1, 1, 4});
  const auto fibers = muscle::make_edge_fibers(mesh, all_elements(mesh), 2, 2.77e5, muscle::ForceSplit::cross_section, 0.0);
  ASSERT_EQ(fibers.size(), 32u);
  for (const auto& f : fibers) {
    EXPECT_NEAR(f.rest_length, 0.75, 1e-12);
    EXPECT_NEAR(f.max_force, 2.77e5 / 4, 1e-6);
    // along z only
    EXPECT_NEAR(std::abs(mesh.nodes(f.node_b, 2) - mesh.nodes(f.node_a, 2)), 0.75, 1e-12);
  }
}

TEST(FiberBundle, PaperSplit) {
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 6.0}, {1, 1, 4});
  const auto fibers = muscle::make_edge_fibers(mesh, all_elements(mesh), 2, 2.77e5, muscle::ForceSplit::paper, 0.0);
  ASSERT_EQ(fibers.size(), 32u);
  for (const auto& f : fibers) EXPECT_NEAR(f.max_force, 8656.25, 1e-9);  // the paper prints 8656.2
}

TEST(FiberBundle, SharedEdgesCarryTheirWholeCrossSection) {
  // 2 x 2 bricks in cross-section: 9 longitudinal edge lines, the centre one
  // shared by four bricks (area 4 x 1/4 of a brick), the corners by one
  const fem::Mesh mesh = fem::generate_box({2.0, 2.0, 6.0}, {2, 2, 3});
  const auto fibers = muscle::make_edge_fibers(mesh, all_elements(mesh), 2, 1000.0, muscle::ForceSplit::cross_section, 0.0);
  ASSERT_EQ(fibers.size(), 9u * 3 * 2);
  // every layer of parallel fibers adds up to F0
  std::map<long, double> layer_force;
  for (const auto& f : fibers) layer_force[std::lround(1000 * std::min(mesh.nodes(f.node_a, 2), mesh.nodes(f.node_b, 2)))] += f.max_force;
  EXPECT_EQ(layer_force.size(), 6u);
  for (const auto& [z, force] : layer_force) EXPECT_NEAR(force, 1000.0, 1e-9) << z;
}

// A world fiber direction picks, element by element, the natural direction
// along it: on a column whose upper brick is numbered a quarter turn about
// x (its zeta runs along world y), "zeta" puts that brick's fibers across
// the muscle, [0, 0, 1] keeps every fiber along it, and on a plain box a
// world axis gives exactly the natural direction's fibers.
TEST(FiberBundle, WorldDirectionFollowsEachElementsOrientation) {
  using myofem::fem::hex20::natural_coords;
  myofem::fem::Mesh mesh = myofem::fem::generate_box({1.0, 1.0, 2.0}, {1, 1, 2});
  std::array<int, 20> turned{};  // the node at natural (x, y, z) goes where (x, -z, y) was: eta <-> zeta
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      if (natural_coords[j][0] == natural_coords[i][0] && natural_coords[j][1] == -natural_coords[i][2] &&
          natural_coords[j][2] == natural_coords[i][1])
        turned[i] = j;
  const auto upper = mesh.elements.row(1).eval();
  for (int i = 0; i < 20; ++i) mesh.elements(1, i) = upper(turned[i]);

  const std::vector<int> all = all_elements(mesh);
  EXPECT_EQ(myofem::muscle::natural_directions_along(mesh, all, {0.0, 0.0, 1.0}), (std::vector<int>{2, 1}));
  auto along_z = [&](const std::vector<myofem::muscle::Fiber>& fibers) {
    int count = 0;
    for (const auto& f : fibers) {
      const Eigen::Vector3d d = (mesh.nodes.row(f.node_b) - mesh.nodes.row(f.node_a)).transpose().normalized();
      count += std::abs(d.z()) > 1.0 - 1e-12;
    }
    return count;
  };
  const auto natural = myofem::muscle::make_edge_fibers(mesh, all, 2, 1e5, myofem::muscle::ForceSplit::series, 0.0);
  const auto world = myofem::muscle::make_edge_fibers(mesh, all, myofem::muscle::natural_directions_along(mesh, all, {0.0, 0.0, 1.0}),
                                                      1e5, myofem::muscle::ForceSplit::series, 0.0);
  EXPECT_EQ(world.size(), 16u);
  EXPECT_EQ(along_z(world), 16);
  EXPECT_EQ(along_z(natural), 8);  // the lower brick's only

  const myofem::fem::Mesh box = myofem::fem::generate_box({3.0, 1.0, 1.0}, {3, 1, 1});
  const std::vector<int> box_all = all_elements(box);
  const auto xi = myofem::muscle::make_edge_fibers(box, box_all, 0, 1e5, myofem::muscle::ForceSplit::series, 0.0);
  const auto x = myofem::muscle::make_edge_fibers(box, box_all, myofem::muscle::natural_directions_along(box, box_all, {-2.0, 0.1, 0.0}),
                                                  1e5, myofem::muscle::ForceSplit::series, 0.0);
  ASSERT_EQ(x.size(), xi.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(x[i].node_a, xi[i].node_a);
    EXPECT_EQ(x[i].node_b, xi[i].node_b);
    EXPECT_DOUBLE_EQ(x[i].max_force, xi[i].max_force);
  }
}
