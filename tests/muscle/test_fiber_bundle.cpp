// Fiber layout and force split on the paper's frog mesh: 8 fibers per brick
// along the longitudinal edges (32 in all); the cross-section split gives
// F0 / 4 to each of the four parallel fibers so the muscle pulls F0 at rest;
// the paper's split gives F0 / 32 = 8656.2 dyne each. Shared edges of a
// multi-brick cross-section are one fiber serving all adjacent bricks.

#include <gtest/gtest.h>

#include "fem/box_mesh.hpp"
#include "muscle/fiber_bundle.hpp"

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
