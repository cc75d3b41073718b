// Natural frequencies: a free (unsupported) mesh has exactly six rigid-body
// modes at zero frequency; a held one has none; mode shapes are M-orthonormal.

#include <gtest/gtest.h>

#include "fem/box_mesh.hpp"
#include "fem/elastic_body.hpp"
#include "solve/modal_analysis.hpp"

using namespace myofem;

TEST(Modes, FreeMeshHasExactlySixRigidModes) {
  const fem::ElasticBody body(fem::generate_box({1.0, 1.5, 6.0}, {2, 2, 4}), {1000.0, 0.49, 1.04}, {});
  const solve::Modes modes = solve::lowest_modes(body, 10);
  const double first_elastic = modes.eigenvalues[6];
  ASSERT_GT(first_elastic, 0.0);
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(modes.eigenvalues[i]), 1e-8 * first_elastic) << i;
  for (int i = 7; i < 10; ++i) EXPECT_GE(modes.eigenvalues[i], first_elastic);
}

TEST(Modes, HeldMeshHasNoZeroModesAndOrthonormalShapes) {
  fem::Mesh mesh = fem::generate_box({1.0, 1.0, 6.0}, {1, 1, 4});
  std::vector<int> fixed;
  for (int n : mesh.node_sets.at("ZMIN"))
    for (int d = 0; d < 3; ++d) fixed.push_back(3 * n + d);
  const fem::ElasticBody body(mesh, {1000.0, 0.49, 1.04}, fixed);
  const solve::Modes modes = solve::lowest_modes(body, 6);
  EXPECT_GT(modes.eigenvalues[0], 0.0);
  const Eigen::MatrixXd gram = modes.shapes.transpose() * body.consistent_mass() * modes.shapes;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-8);
  // Rayleigh quotients equal the eigenvalues
  const Eigen::MatrixXd k = modes.shapes.transpose() * body.stiffness() * modes.shapes;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(k(i, i), modes.eigenvalues[i], 1e-8 * modes.eigenvalues[i]);
}
