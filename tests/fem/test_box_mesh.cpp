// The structured generator: the paper's frog mesh (4 bricks in one column)
// has 56 nodes and 168 DOF; node sets cover the faces; volumes add up.

#include <gtest/gtest.h>

#include "fem/box_mesh.hpp"
#include "fem/element_geometry.hpp"
#include "fem/element_matrices.hpp"

using namespace myofem::fem;

TEST(BoxMesh, FrogColumnCounts) {
  const Mesh mesh = generate_box({1.0, 1.0, 6.0}, {1, 1, 4});
  EXPECT_EQ(mesh.num_nodes(), 56);
  EXPECT_EQ(mesh.num_elements(), 4);
  EXPECT_EQ(mesh.num_dofs(), 168);
  EXPECT_EQ(mesh.node_sets.at("ZMIN").size(), 8u);
  EXPECT_EQ(mesh.node_sets.at("ZMAX").size(), 8u);
  // a side face of a 1 x 4 column: 2 x 5 corners + 1 x 5 + 2 x 4 mid-edge nodes
  EXPECT_EQ(mesh.node_sets.at("XMIN").size(), 23u);
}

TEST(BoxMesh, GeneralCountsAndVolume) {
  const Eigen::Vector3i div(3, 2, 5);
  const Mesh mesh = generate_box({1.5, 2.0, 7.0}, div, {-1.0, 0.5, 2.0});
  const int cx = div[0] + 1, cy = div[1] + 1, cz = div[2] + 1;
  const int corners = cx * cy * cz;
  const int edges = div[0] * cy * cz + cx * div[1] * cz + cx * cy * div[2];
  EXPECT_EQ(mesh.num_nodes(), corners + edges);
  double volume = 0.0;
  for (int e = 0; e < mesh.num_elements(); ++e) {
    const auto coords = mesh.element_coords(e);
    ASSERT_FALSE(find_invalid_jacobian(coords, gauss_hex(3)).has_value());
    volume += element_volume(reference_shapes(coords, gauss_hex(3)));
  }
  EXPECT_NEAR(volume, 1.5 * 2.0 * 7.0, 1e-12);
  for (int n : mesh.node_sets.at("ZMAX")) EXPECT_DOUBLE_EQ(mesh.nodes(n, 2), 9.0);
  for (int n : mesh.node_sets.at("XMIN")) EXPECT_DOUBLE_EQ(mesh.nodes(n, 0), -1.0);
}
