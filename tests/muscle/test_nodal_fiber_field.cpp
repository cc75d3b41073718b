// A value per fiber spread to the nodes (muscle/nodal_fiber_field.hpp): a
// uniform value stays uniform on every node of the muscle's elements (the
// mid-edge nodes across the fibers too); a value linear along the fibers is
// reproduced where the fibers meet; nodes outside the muscle stay zero.

#include <gtest/gtest.h>

#include "fem/box_mesh.hpp"
#include "muscle/fiber_bundle.hpp"
#include "muscle/nodal_fiber_field.hpp"

using namespace myofem;

TEST(NodalFiberField, UniformStaysUniformAndLinearIsReproduced) {
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 4.0}, {1, 1, 4}, Eigen::Vector3d::Zero());
  const std::vector<int> muscle{0, 1, 2};  // the top element has no fibers
  const auto fibers = muscle::make_edge_fibers(mesh, muscle, 2, 1.0, muscle::ForceSplit::series, 0.0);
  const Eigen::VectorXd uniform = muscle::nodal_fiber_field(mesh, fibers, Eigen::VectorXd::Constant(fibers.size(), 1.7), muscle);
  for (int e : muscle)
    for (int a = 0; a < fem::hex20::num_nodes; ++a) EXPECT_DOUBLE_EQ(uniform[mesh.elements(e, a)], 1.7);
  for (int n = 0; n < mesh.num_nodes(); ++n)
    if (mesh.nodes(n, 2) > 3.0 + 1e-9) EXPECT_EQ(uniform[n], 0.0) << "outside the muscle";

  // each fiber's value: the height of its midpoint; the mean at a node where two meet is its height
  Eigen::VectorXd heights(fibers.size());
  for (std::size_t i = 0; i < fibers.size(); ++i)
    heights[i] = 0.5 * (mesh.nodes(fibers[i].node_a, 2) + mesh.nodes(fibers[i].node_b, 2));
  const Eigen::VectorXd linear = muscle::nodal_fiber_field(mesh, fibers, heights, muscle);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double z = mesh.nodes(n, 2);
    if (z > 0.01 && z < 2.99) EXPECT_NEAR(linear[n], z, 1e-12) << "node at z = " << z;
  }
}
