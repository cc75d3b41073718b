// Element integrals of a distorted 20-node brick: symmetric positive
// semi-definite stiffness with exactly the six rigid-body motions in its null
// space, mass and body force that integrate to rho V and rho V g, positive HRZ
// masses, and the scaling laws K ~ E L, M ~ rho L^3.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <random>

#include "fem/element_geometry.hpp"
#include "fem/element_matrices.hpp"

using namespace myofem::fem;

namespace {

/// The reference cube mapped to [0,2]x[0,1]x[0,3], every node moved by up to 8%.
hex20::NodeCoords distorted_brick(double scale = 1.0) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  hex20::NodeCoords x;
  for (int i = 0; i < hex20::num_nodes; ++i) {
    const auto& c = hex20::natural_coords[i];
    x.row(i) = Eigen::RowVector3d(1.0 + c[0] + u(rng), 0.5 * (1 + c[1]) + u(rng), 1.5 * (1 + c[2]) + u(rng));
  }
  return scale * x;
}

Eigen::Matrix<double, hex20::num_dofs, 6> rigid_modes(const hex20::NodeCoords& x) {
  Eigen::Matrix<double, hex20::num_dofs, 6> r = Eigen::Matrix<double, hex20::num_dofs, 6>::Zero();
  for (int a = 0; a < hex20::num_nodes; ++a) {
    for (int d = 0; d < 3; ++d) r(3 * a + d, d) = 1.0;
    const Eigen::Vector3d p = x.row(a).transpose();
    for (int d = 0; d < 3; ++d) {
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      axis[d] = 1.0;
      r.block<3, 1>(3 * a, 3 + d) = axis.cross(p);
    }
  }
  return r;
}

}  // namespace

TEST(ElementMatrices, DistortedBrickIsValid) {
  EXPECT_FALSE(find_invalid_jacobian(distorted_brick(), gauss_hex(3)).has_value());
}

TEST(ElementMatrices, InvertedBrickIsRejected) {
  hex20::NodeCoords x = distorted_brick();
  x.col(2) *= -1.0;  // mirror: negative Jacobian everywhere
  const auto bad = find_invalid_jacobian(x, gauss_hex(3));
  ASSERT_TRUE(bad.has_value());
  EXPECT_LT(bad->determinant, 0.0);
}

TEST(ElementMatrices, StiffnessHasExactlyTheRigidNullSpace) {
  const auto x = distorted_brick();
  const auto shapes = reference_shapes(x, gauss_hex(3));
  hex20::ElementMatrix k;
  element_stiffness(shapes, isotropic_elasticity(1000.0, 0.3), k);
  EXPECT_LT((k - k.transpose()).norm(), 1e-14 * k.norm());
  EXPECT_LT((k * rigid_modes(x)).norm(), 1e-10 * k.norm());
  Eigen::SelfAdjointEigenSolver<hex20::ElementMatrix> eig(k);
  const auto& ev = eig.eigenvalues();
  const double largest = ev.maxCoeff();
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(ev[i]), 1e-10 * largest);
  EXPECT_GT(ev[6], 1e-6 * largest);  // full 3x3x3 rule: no spurious zero-energy modes
}

TEST(ElementMatrices, MassAndBodyForceIntegrateExactly) {
  const auto x = distorted_brick();
  const auto shapes = reference_shapes(x, gauss_hex(3));
  const double rho = 1.04;
  const double volume = element_volume(shapes);
  EXPECT_NEAR(volume, element_volume(reference_shapes(x, gauss_hex(4))), 1e-12 * volume);

  hex20::ElementMatrix m;
  element_consistent_mass(shapes, rho, m);
  const auto r = rigid_modes(x);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(r.col(d).dot(m * r.col(d)), rho * volume, 1e-12);

  hex20::ElementVector lumped;
  element_lumped_mass(shapes, rho, lumped);
  EXPECT_GT(lumped.minCoeff(), 0.0);
  EXPECT_NEAR(lumped.sum(), 3.0 * rho * volume, 1e-12);

  hex20::ElementVector f;
  const Eigen::Vector3d g(0.0, -980.0, 10.0);
  element_body_force(shapes, rho, g, f);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(r.col(d).dot(f), rho * volume * g[d], 1e-9);
}

TEST(ElementMatrices, ScaleLaws) {
  const double s = 1e3;  // the same element in other units
  hex20::ElementMatrix k1, ks, m1, ms;
  const auto d = isotropic_elasticity(1000.0, 0.49);
  const auto shapes1 = reference_shapes(distorted_brick(), gauss_hex(3));
  const auto shapess = reference_shapes(distorted_brick(s), gauss_hex(3));
  element_stiffness(shapes1, d, k1);
  element_stiffness(shapess, d, ks);
  element_consistent_mass(shapes1, 1.0, m1);
  element_consistent_mass(shapess, 1.0, ms);
  EXPECT_LT((ks - s * k1).norm(), 1e-12 * ks.norm());
  EXPECT_LT((ms - s * s * s * m1).norm(), 1e-12 * ms.norm());
}
