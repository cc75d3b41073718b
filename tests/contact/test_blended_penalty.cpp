// The penalty energy blended over nearby triangles: one candidate is the
// penalty law itself; its gradient and Hessian are the derivatives of its
// energy (central differences) where two candidates compete; and in the
// valley of a concave crease the force turns continuously across the
// bisector, where the closest face's force jumps. Also the law's energy:
// dP/dd = -p.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

#include "contact/blended_penalty.hpp"

using namespace myofem;

namespace {

const contact::PenaltyLaw law{2e5, 0.04};

/// Two faces of a V-shaped valley along y, opening upward, each tilted
/// `half_angle` from the horizontal: their planes through the origin, the
/// point x above them. Each candidate's distance is the plane's (linear in x:
/// no Hessian); local coordinates are x alone.
std::vector<contact::PenaltyCandidate> valley(const Eigen::Vector3d& x, double half_angle) {
  std::vector<contact::PenaltyCandidate> out;
  for (double side : {-1.0, 1.0}) {
    // the face x side > 0 rises with x side: its upward normal leans toward -side
    const Eigen::Vector3d normal(-side * std::sin(half_angle), 0.0, std::cos(half_angle));
    contact::PenaltyCandidate c;
    c.distance = normal.dot(x);
    c.gradient = normal;
    c.hessian = Eigen::Matrix3d::Zero();
    out.push_back(c);
  }
  return out;
}

double energy_at(const Eigen::Vector3d& x, double half_angle, double blend) {
  return contact::blended_penalty(law, blend, valley(x, half_angle), false).energy;
}

}  // namespace

TEST(PenaltyLaw, ItsEnergyDecreasesAsTheForceSays) {
  EXPECT_EQ(law.energy(0.05), 0.0);
  EXPECT_EQ(law.energy(0.04), 0.0);
  for (double d = -0.1; d < 0.05; d += 0.0031) {
    const double h = 1e-7;
    EXPECT_NEAR(-(law.energy(d + h) - law.energy(d - h)) / (2 * h), law(d).force, 1e-4 * (1.0 + law(d).force)) << d;
  }
}

TEST(BlendedPenalty, OneCandidateIsThePenaltyLawItself) {
  contact::PenaltyCandidate c;
  c.distance = 0.013;
  c.gradient = Eigen::Vector3d(0.0, 0.6, 0.8);
  c.hessian = Eigen::Matrix3d::Identity() * 3.0;
  const auto b = contact::blended_penalty(law, 0.004, {c}, true);
  EXPECT_DOUBLE_EQ(b.energy, law.energy(0.013));
  EXPECT_TRUE(b.gradient.isApprox(-law(0.013).force * c.gradient, 1e-14));
  const Eigen::Matrix3d expected = -law(0.013).slope * c.gradient * c.gradient.transpose() - law(0.013).force * c.hessian;
  EXPECT_TRUE(b.hessian.isApprox(expected, 1e-12));
  EXPECT_TRUE(b.normal.isApprox(c.gradient, 1e-15));
}

TEST(BlendedPenalty, GradientAndHessianAreTheEnergysDerivatives) {
  // near the valley's bisector, where both faces weigh, inside and outside the layer
  const double half_angle = 0.3, blend = 0.004;
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.0003, 0.1, 0.02), Eigen::Vector3d(-0.0011, 0.0, 0.035),
                                   Eigen::Vector3d(0.0005, 0.0, -0.01)}) {
    const auto b = contact::blended_penalty(law, blend, valley(x, half_angle), true);
    const double h = 1e-7;
    Eigen::Vector3d fd_gradient;
    Eigen::Matrix3d fd_hessian;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d step = h * Eigen::Vector3d::Unit(k);
      fd_gradient[k] = (energy_at(x + step, half_angle, blend) - energy_at(x - step, half_angle, blend)) / (2 * h);
      fd_hessian.col(k) = (contact::blended_penalty(law, blend, valley(x + step, half_angle), false).gradient -
                           contact::blended_penalty(law, blend, valley(x - step, half_angle), false).gradient) /
                          (2 * h);
    }
    const double scale = b.hessian.cwiseAbs().maxCoeff();
    std::printf("x = (%.4f, %.2f, %.3f): |grad - FD| / |grad| %.1e, |H - FD| / |H| %.1e\n", x.x(), x.y(), x.z(),
                (b.gradient - fd_gradient).norm() / b.gradient.norm(), (b.hessian - fd_hessian).cwiseAbs().maxCoeff() / scale);
    EXPECT_LT((b.gradient - fd_gradient).norm(), 1e-6 * b.gradient.norm());
    EXPECT_LT((b.hessian - fd_hessian).cwiseAbs().maxCoeff(), 1e-5 * scale);
    EXPECT_LT((b.hessian - b.hessian.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale);
  }
}

TEST(BlendedPenalty, InAValleyTheForceTurnsAcrossTheBisectorInsteadOfJumping) {
  // a point resting 0.02 cm up in a 10-degree valley: the closest face's
  // force jumps by 2 p sin(5 deg) sideways at the bisector; blended, the
  // sideways force changes by a small fraction of that between neighbouring
  // samples 1e-6 cm apart, and is zero on the bisector by symmetry
  const double half_angle = 5.0 * M_PI / 180.0, blend = 0.004, height = 0.02;
  const double jump = 2.0 * law(height * std::cos(half_angle)).force * std::sin(half_angle);
  double largest_step = 0.0, previous = 0.0;
  for (int i = -200; i <= 200; ++i) {
    const Eigen::Vector3d x(1e-6 * i, 0.0, height);
    const double sideways = -contact::blended_penalty(law, blend, valley(x, half_angle), false).gradient.x();
    if (i > -200) largest_step = std::max(largest_step, std::abs(sideways - previous));
    previous = sideways;
    if (i == 0) {
      EXPECT_NEAR(sideways, 0.0, 1e-9 * jump);
    }
  }
  // the force points back toward the bisector on either side (the valley holds the point)
  EXPECT_GT(-contact::blended_penalty(law, blend, valley({-1e-3, 0.0, height}, half_angle), false).gradient.x(), 0.0);
  std::printf("closest-face jump %.1f dyne; blended, the largest change over 1e-6 cm %.3f dyne\n", jump, largest_step);
  EXPECT_LT(largest_step, 0.01 * jump);
}
