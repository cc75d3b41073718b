// Patch test: on a distorted mesh (interior corners and mid-edge nodes moved,
// so elements are curved and non-affine), a linear displacement field imposed
// on the boundary is reproduced at every interior node, and the element
// stresses it causes balance without any load.

#include <gtest/gtest.h>

#include <random>

#include "fem/box_mesh.hpp"
#include "fem/elastic_body.hpp"
#include "solve/linear_static.hpp"

using namespace myofem;

namespace {

/// A 3 x 3 x 3 box mesh whose interior nodes are moved by up to 8% of a brick.
fem::Mesh distorted_box() {
  fem::Mesh mesh = fem::generate_box({3.0, 3.0, 3.0}, {3, 3, 3});
  std::vector<bool> on_boundary(mesh.num_nodes(), false);
  for (const char* face : {"XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"})
    for (int n : mesh.node_sets.at(face)) on_boundary[n] = true;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  for (int n = 0; n < mesh.num_nodes(); ++n)
    if (!on_boundary[n])
      for (int d = 0; d < 3; ++d) mesh.nodes(n, d) += u(rng);
  return mesh;
}

}  // namespace

TEST(PatchTest, LinearFieldReproducedInsideDistortedMesh) {
  const fem::Mesh mesh = distorted_box();
  std::vector<int> boundary_dofs;
  for (const char* face : {"XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"})
    for (int n : mesh.node_sets.at(face))
      for (int d = 0; d < 3; ++d) boundary_dofs.push_back(3 * n + d);
  std::sort(boundary_dofs.begin(), boundary_dofs.end());
  boundary_dofs.erase(std::unique(boundary_dofs.begin(), boundary_dofs.end()), boundary_dofs.end());

  Eigen::Matrix3d gradient;
  gradient << 1e-3, 2e-3, -5e-4, -1e-3, 3e-3, 7e-4, 4e-4, -2e-3, 1.5e-3;
  const Eigen::Vector3d offset(0.01, -0.02, 0.005);
  Eigen::VectorXd exact(mesh.num_dofs());
  for (int n = 0; n < mesh.num_nodes(); ++n)
    exact.segment<3>(3 * n) = gradient * mesh.nodes.row(n).transpose() + offset;

  for (double nu : {0.3, 0.49}) {
    const fem::ElasticBody body(mesh, {1000.0, nu, 1.04}, boundary_dofs);
    ASSERT_GT(body.dofs().num_free(), 0);
    const Eigen::VectorXd u =
        solve::solve_linear_static(body, Eigen::VectorXd::Zero(body.dofs().num_free()), exact);
    EXPECT_LT((u - exact).cwiseAbs().maxCoeff(), 1e-10 * exact.cwiseAbs().maxCoeff()) << "nu = " << nu;
  }
}
