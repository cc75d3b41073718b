// The hinge's kinematics, its closed-form inverse kinematics against a
// brute-force angle scan, and the hinged body's generalized force against
// finite differences.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "rigid/hinge_inverse_kinematics.hpp"
#include "rigid/hinge_joint.hpp"
#include "rigid/hinged_body.hpp"

using myofem::rigid::HingeJoint;
using myofem::rigid::HingedBody;

namespace {

Eigen::Vector3d random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(rng), u(rng), u(rng)};
}

HingeJoint random_joint(std::mt19937& rng) {
  HingeJoint joint;
  joint.hinge = random_vector(rng, 3.0);
  joint.axis = random_vector(rng, 1.0).normalized();
  joint.rest_angle = std::uniform_real_distribution<double>(-0.5, 0.5)(rng);
  return joint;
}

/// The angle of [min, max] whose point is nearest the target, by scanning.
std::pair<double, double> scan(const HingeJoint& joint, const Eigen::Vector3d& rest_point, const Eigen::Vector3d& target,
                               int steps) {
  double best_angle = joint.min_angle, best = 1e300;
  for (int k = 0; k <= steps; ++k) {
    const double angle = joint.min_angle + (joint.max_angle - joint.min_angle) * k / steps;
    const double d = (joint.point(rest_point, angle) - target).norm();
    if (d < best) {
      best = d;
      best_angle = angle;
    }
  }
  return {best_angle, best};
}

}  // namespace

TEST(HingeJoint, RotatesAboutTheAxisThroughTheHinge) {
  HingeJoint joint;
  joint.hinge = {1.0, 2.0, 0.0};
  joint.axis = Eigen::Vector3d::UnitZ();
  // a point 1 below the hinge, at rest angle 0, swings to 1 in +x at 90 degrees
  const Eigen::Vector3d p = joint.point({1.0, 1.0, 0.0}, M_PI / 2);
  EXPECT_NEAR((p - Eigen::Vector3d(2.0, 2.0, 0.0)).norm(), 0.0, 1e-14);
  // the hinge itself and points on the axis stay
  EXPECT_NEAR((joint.point({1.0, 2.0, 5.0}, 1.3) - Eigen::Vector3d(1.0, 2.0, 5.0)).norm(), 0.0, 1e-14);
  // the rest angle is the identity
  joint.rest_angle = 0.7;
  EXPECT_NEAR((joint.point({3.0, -1.0, 2.0}, 0.7) - Eigen::Vector3d(3.0, -1.0, 2.0)).norm(), 0.0, 1e-14);
}

TEST(HingeJoint, RateAndCurvatureMatchFiniteDifferences) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const HingeJoint joint = random_joint(rng);
    const Eigen::Vector3d p = random_vector(rng, 5.0);
    const double angle = std::uniform_real_distribution<double>(-3.0, 3.0)(rng), h = 1e-5;
    const Eigen::Vector3d fd_rate = (joint.point(p, angle + h) - joint.point(p, angle - h)) / (2 * h);
    const Eigen::Vector3d fd_curv = (joint.point_rate(p, angle + h) - joint.point_rate(p, angle - h)) / (2 * h);
    EXPECT_LT((fd_rate - joint.point_rate(p, angle)).norm(), 1e-8);
    EXPECT_LT((fd_curv - joint.point_curvature(p, angle)).norm(), 1e-8);
  }
}

// The closed form against a scan of 100001 angles: never farther than the
// scan's best, and at the scan's angle to within its spacing.
TEST(HingeInverseKinematics, AgreesWithABruteForceScan) {
  std::mt19937 rng(11);
  const int steps = 100000;
  double worst_excess = -1e300, worst_angle = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    HingeJoint joint = random_joint(rng);
    if (trial % 2 == 0) {  // half of them with limits that often exclude the free optimum
      const double a = std::uniform_real_distribution<double>(-3.0, 1.0)(rng);
      joint.min_angle = a;
      joint.max_angle = a + std::uniform_real_distribution<double>(0.2, 2.5)(rng);
    }
    const Eigen::Vector3d rest_point = joint.hinge + random_vector(rng, 5.0);
    const Eigen::Vector3d target = joint.hinge + random_vector(rng, 6.0);
    const auto follow = myofem::rigid::follow_target(joint, rest_point, target);
    const auto [scan_angle, scan_distance] = scan(joint, rest_point, target, steps);
    ASSERT_GE(follow.angle, joint.min_angle - 1e-12);
    ASSERT_LE(follow.angle, joint.max_angle + 1e-12);
    EXPECT_LE(follow.distance, scan_distance + 1e-12) << "trial " << trial;
    EXPECT_NEAR(follow.distance, (joint.point(rest_point, follow.angle) - target).norm(), 1e-12);
    const double spacing = (joint.max_angle - joint.min_angle) / steps;
    EXPECT_NEAR(follow.angle, scan_angle, 2 * spacing + 1e-9) << "trial " << trial;
    worst_excess = std::max(worst_excess, follow.distance - scan_distance);
    worst_angle = std::max(worst_angle, std::abs(follow.angle - scan_angle) / spacing);
  }
  std::printf("IK vs scan: closed form minus scan distance at most %.3g cm; angle within %.3f scan spacings\n",
              worst_excess, worst_angle);
}

TEST(HingeInverseKinematics, ReachesAReachableTargetExactly) {
  HingeJoint joint;
  joint.axis = Eigen::Vector3d::UnitZ();
  joint.min_angle = 0.0;
  joint.max_angle = 150.0 * M_PI / 180.0;
  const Eigen::Vector3d insertion(1.0, -4.0, 0.3);
  for (double degrees : {0.0, 10.0, 45.0, 90.0, 149.0}) {
    const Eigen::Vector3d target = joint.point(insertion, degrees * M_PI / 180.0);
    const auto follow = myofem::rigid::follow_target(joint, insertion, target);
    EXPECT_NEAR(follow.angle * 180.0 / M_PI, degrees, 1e-10);
    EXPECT_LT(follow.distance, 1e-12);
  }
  // a target on the axis leaves every angle as good: the rest angle
  EXPECT_DOUBLE_EQ(myofem::rigid::follow_target(joint, insertion, {0.0, 0.0, 2.0}).angle, 0.0);
}

TEST(HingedBody, StiffnessIsMinusTheDerivativeOfTheGeneralizedForce) {
  HingedBody body;
  body.joint.axis = Eigen::Vector3d(0.2, 0.1, 1.0).normalized();
  body.joint.min_angle = 0.0;
  body.joint.max_angle = 2.5;
  body.mass = 1500.0;
  body.center_of_mass = {0.5, -13.0, 0.2};
  body.hand = {0.6, -30.0, 0.0};
  body.hand_mass = 800.0;
  body.insertion = {1.8, -4.0, 0.0};
  body.applied_force = {2e6, 5e5, -1e5};
  body.damping = 3e5;
  body.limit_stiffness = 1e9;
  const Eigen::Vector3d gravity(0.0, -980.0, 0.0);
  for (double angle : {-0.2, 0.3, 1.2, 2.4, 2.7}) {  // below, inside and above the limits
    const double h = 1e-6;
    const double fd = -(body.generalized_force(angle + h, 0.0, gravity) - body.generalized_force(angle - h, 0.0, gravity)) / (2 * h);
    EXPECT_NEAR(body.stiffness(angle, gravity), fd, 1e-6 * std::max(1.0, std::abs(fd))) << "angle " << angle;
  }
  EXPECT_NEAR(body.generalized_force(1.0, 2.0, gravity) - body.generalized_force(1.0, 0.0, gravity), -2.0 * body.damping, 1e-6);
  // the rod: m L^2 / 3 + m_h L^2
  EXPECT_NEAR(body.rod_inertia(), (1500.0 / 3.0 + 800.0) * (0.36 + 900.0), 1e-6);
}
