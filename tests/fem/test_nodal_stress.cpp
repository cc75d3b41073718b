// Nodal von Mises stress (fem/nodal_stress.hpp) against uniaxial tension:
// a box stretched by epsilon along x with the lateral contraction -nu epsilon
// is in uniaxial stress sigma_xx = E epsilon, whose von Mises equivalent is
// E epsilon at every node, for the linear law; the corotational law gives the
// same after a rigid rotation of the stretched box; the neo-Hookean law
// agrees to first order in the strain.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "fem/box_mesh.hpp"
#include "fem/nodal_stress.hpp"

using namespace myofem;

namespace {

const fem::MaterialConstants material{1000.0, 0.3, 1.0};

Eigen::VectorXd stretched(const fem::Mesh& mesh, double strain, const Eigen::Matrix3d& rotation) {
  Eigen::VectorXd u(3 * mesh.num_nodes());
  const Eigen::Vector3d stretch(1.0 + strain, 1.0 - 0.3 * strain, 1.0 - 0.3 * strain);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const Eigen::Vector3d x = mesh.nodes.row(n).transpose();
    u.segment<3>(3 * n) = rotation * stretch.cwiseProduct(x) - x;
  }
  return u;
}

}  // namespace

TEST(NodalStress, UniaxialTensionGivesEEpsilonEverywhere) {
  const fem::Mesh mesh = fem::generate_box({2.0, 1.0, 1.0}, {2, 1, 1}, Eigen::Vector3d::Zero());
  const double strain = 1e-3;
  const Eigen::VectorXd linear = fem::nodal_von_mises(mesh, material, std::nullopt, stretched(mesh, strain, Eigen::Matrix3d::Identity()));
  for (int n = 0; n < mesh.num_nodes(); ++n) EXPECT_NEAR(linear[n], 1000.0 * strain, 1e-9) << n;

  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 0.5).normalized()).toRotationMatrix();
  const Eigen::VectorXd rotated = stretched(mesh, strain, turn);
  const Eigen::VectorXd corotational = fem::nodal_von_mises(mesh, material, fem::NonlinearModel::corotational, rotated);
  const Eigen::VectorXd neo_hookean = fem::nodal_von_mises(mesh, material, fem::NonlinearModel::neo_hookean, rotated);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    EXPECT_NEAR(corotational[n], 1000.0 * strain, 1e-6) << n;
    EXPECT_NEAR(neo_hookean[n], 1000.0 * strain, 1e-2 * 1000.0 * strain) << n;
  }
  // the linear law is not rotation invariant: a rigid turn reads as stress
  const Eigen::VectorXd linear_rotated = fem::nodal_von_mises(mesh, material, std::nullopt, rotated);
  EXPECT_GT(linear_rotated.maxCoeff(), 10.0 * 1000.0 * strain);
}

TEST(NodalStress, VonMisesOfSimpleStates) {
  Eigen::Matrix3d uniaxial = Eigen::Matrix3d::Zero();
  uniaxial(0, 0) = 5.0;
  EXPECT_DOUBLE_EQ(fem::von_mises(uniaxial), 5.0);
  EXPECT_NEAR(fem::von_mises(Eigen::Matrix3d::Identity() * 7.0), 0.0, 1e-12);  // hydrostatic
  Eigen::Matrix3d shear = Eigen::Matrix3d::Zero();
  shear(0, 1) = shear(1, 0) = 2.0;
  EXPECT_NEAR(fem::von_mises(shear), 2.0 * std::sqrt(3.0), 1e-12);
}
