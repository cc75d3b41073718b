// Plane, sphere and capsule signed distances against their closed forms
// (written out independently here), the ellipsoid's closest point against the
// Lagrange condition and a dense sampling of its surface, and every gradient
// and Hessian against central differences of the distance itself.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "contact/capsule_distance.hpp"
#include "contact/ellipsoid_distance.hpp"
#include "contact/placement.hpp"
#include "contact/plane_distance.hpp"
#include "contact/sphere_distance.hpp"
#include "distance_checks.hpp"

using namespace myofem;
using myofem::testing::derivative_errors;
using myofem::testing::sample_points;

TEST(PlaneDistance, IsTheSignedHeightAboveThePlane) {
  const contact::PlaneDistance plane(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0, 0, 2));
  EXPECT_DOUBLE_EQ(plane.evaluate({5, -7, 4.5}).distance, 1.5);
  EXPECT_DOUBLE_EQ(plane.evaluate({0, 0, 2}).distance, -1.0);
  const contact::PlaneDistance tilted(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 0));
  EXPECT_NEAR(tilted.evaluate({1, 0, 9}).distance, std::sqrt(0.5), 1e-15);
  EXPECT_TRUE(tilted.evaluate({1, 0, 9}).normal.isApprox(Eigen::Vector3d(1, 1, 0).normalized()));
  EXPECT_EQ(tilted.evaluate({1, 0, 9}).hessian, Eigen::Matrix3d::Zero());
  EXPECT_THROW(contact::PlaneDistance(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(SphereDistance, IsDistanceToTheCentreMinusTheRadius) {
  const Eigen::Vector3d c(0.5, -1.0, 2.0);
  const contact::SphereDistance sphere(c, 1.5);
  for (const auto& x : sample_points(200, Eigen::Vector3d::Constant(-3), Eigen::Vector3d::Constant(4))) {
    const auto s = sphere.evaluate(x);
    EXPECT_NEAR(s.distance, std::sqrt((x - c).dot(x - c)) - 1.5, 1e-14);
    const auto e = derivative_errors(sphere, x);
    EXPECT_LT(e.gradient, 1e-8);
    EXPECT_LT(e.hessian, 1e-6 / std::min(1.0, (x - c).squaredNorm()));
  }
  EXPECT_DOUBLE_EQ(sphere.evaluate(c).distance, -1.5);  // the centre: deepest, any normal
  EXPECT_THROW(contact::SphereDistance(c, 0.0), std::invalid_argument);
}

namespace {

/// The capsule's closed form: distance to the segment minus the radius.
double capsule_closed_form(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((x - a).dot(ab) / ab.dot(ab), 0.0, 1.0);
  return (x - (a + t * ab)).norm() - r;
}

}  // namespace

TEST(CapsuleDistance, IsDistanceToTheSegmentMinusTheRadius) {
  const Eigen::Vector3d a(-1, 0.5, 0), b(2, 1.5, 1);
  const contact::CapsuleDistance capsule(a, b, 0.7);
  double worst_gradient = 0, worst_hessian = 0;
  for (const auto& x : sample_points(300, Eigen::Vector3d::Constant(-3), Eigen::Vector3d::Constant(4))) {
    EXPECT_NEAR(capsule.evaluate(x).distance, capsule_closed_form(x, a, b, 0.7), 1e-13);
    const auto e = derivative_errors(capsule, x);
    worst_gradient = std::max(worst_gradient, e.gradient);
    worst_hessian = std::max(worst_hessian, e.hessian);
  }
  EXPECT_LT(worst_gradient, 1e-7);
  EXPECT_LT(worst_hessian, 1e-4);
  // on the axis, midway: the full radius inside; beyond an end cap: a sphere
  EXPECT_NEAR(capsule.evaluate(0.5 * (a + b)).distance, -0.7, 1e-14);
  const Eigen::Vector3d beyond = b + 2.0 * (b - a).normalized();
  EXPECT_NEAR(capsule.evaluate(beyond).distance, 2.0 - 0.7, 1e-14);
  EXPECT_THROW(contact::CapsuleDistance(a, a, 1.0), std::invalid_argument);
  EXPECT_THROW(contact::CapsuleDistance(a, b, -1.0), std::invalid_argument);
}

namespace {

/// The nearest point of the ellipsoid surface by dense sampling of its
/// parametrisation, refined around the best sample: an independent check of
/// the Newton solution (slow, for a few points).
double sampled_distance(const Eigen::Vector3d& e, const Eigen::Vector3d& y) {
  auto point = [&](double theta, double phi) {
    return Eigen::Vector3d(e[0] * std::sin(theta) * std::cos(phi), e[1] * std::sin(theta) * std::sin(phi),
                           e[2] * std::cos(theta));
  };
  double best = 1e300, best_theta = 0, best_phi = 0;
  double theta_lo = 0, theta_hi = M_PI, phi_lo = -M_PI, phi_hi = M_PI;
  for (int level = 0; level < 6; ++level) {
    const int n = level == 0 ? 400 : 40;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double theta = theta_lo + (theta_hi - theta_lo) * i / n, phi = phi_lo + (phi_hi - phi_lo) * j / n;
        const double d = (point(theta, phi) - y).norm();
        if (d < best) best = d, best_theta = theta, best_phi = phi;
      }
    const double dt = 2 * (theta_hi - theta_lo) / n, dp = 2 * (phi_hi - phi_lo) / n;
    theta_lo = best_theta - dt, theta_hi = best_theta + dt, phi_lo = best_phi - dp, phi_hi = best_phi + dp;
  }
  return best;
}

}  // namespace

TEST(EllipsoidDistance, ClosestPointMeetsTheLagrangeConditionAndDenseSampling) {
  const Eigen::Vector3d e(2.0, 1.0, 0.5);
  int inside = 0;
  for (const auto& y : sample_points(40, Eigen::Vector3d(-3, -2, -1.5), Eigen::Vector3d(3, 2, 1.5), 11)) {
    double t = 0;
    const Eigen::Vector3d p = contact::ellipsoid_closest_point(e, y, &t);
    // on the surface, and y - p along the surface normal D p, with y - p = t D p
    EXPECT_NEAR(p.cwiseQuotient(e).squaredNorm(), 1.0, 1e-12);
    const Eigen::Vector3d normal = p.cwiseQuotient(e.cwiseProduct(e));
    EXPECT_LT((y - p).cross(normal.normalized()).norm(), 1e-11 * (1 + (y - p).norm()));
    EXPECT_LT((y - p - t * normal).norm(), 1e-11);
    const double sampled = sampled_distance(e, y);
    EXPECT_LE((y - p).norm(), sampled + 1e-12);  // no sample is closer
    EXPECT_NEAR((y - p).norm(), sampled, 1e-7);
    inside += y.cwiseQuotient(e).squaredNorm() < 1.0;
  }
  EXPECT_GT(inside, 3);  // the set covers both sides
}

TEST(EllipsoidDistance, HandlesPointsOnTheSymmetryPlanesAndTheCentre) {
  const Eigen::Vector3d e(2.0, 1.0, 0.5);
  // the centre: the nearest points are the ends of the smallest axis
  EXPECT_NEAR(contact::ellipsoid_closest_point(e, Eigen::Vector3d::Zero()).norm(), 0.5, 1e-15);
  // inside, on the plane z = 0 (the smallest axis' plane): the closest point
  // leaves the plane (Eberly's degenerate case)
  for (const Eigen::Vector3d& y : {Eigen::Vector3d(0.3, 0.2, 0.0), Eigen::Vector3d(1.2, 0.0, 0.0),
                                  Eigen::Vector3d(1.9, 0.0, 0.0), Eigen::Vector3d(0.0, 0.9, 0.0),
                                  Eigen::Vector3d(2.5, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 0.3)}) {
    const Eigen::Vector3d p = contact::ellipsoid_closest_point(e, y);
    EXPECT_NEAR(p.cwiseQuotient(e).squaredNorm(), 1.0, 1e-12) << y.transpose();
    EXPECT_NEAR((y - p).norm(), sampled_distance(e, y), 1e-7) << y.transpose();
  }
  // equal radii: a sphere
  const contact::EllipsoidDistance ball(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d::Constant(1.5));
  const contact::SphereDistance sphere(Eigen::Vector3d(1, 1, 1), 1.5);
  for (const auto& x : sample_points(50, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(3)))
    EXPECT_NEAR(ball.evaluate(x).distance, sphere.evaluate(x).distance, 1e-12);
}

TEST(EllipsoidDistance, RotatedPlacedFieldHasMatchingGradientAndHessian) {
  const Eigen::Matrix3d rotation = contact::axis_angle_rotation(Eigen::Vector3d(1, 2, 3), 40.0);
  const Eigen::Vector3d centre(0.5, -0.5, 1.0), radii(2.0, 1.0, 0.6);
  const contact::EllipsoidDistance field(centre, radii, rotation);
  double worst_gradient = 0, worst_hessian = 0;
  int checked = 0;
  for (const auto& x : sample_points(200, Eigen::Vector3d::Constant(-3), Eigen::Vector3d::Constant(4), 5)) {
    // smooth outside, and inside closer to the surface than the smallest
    // radius of curvature (0.6^2 / 2 = 0.18 cm), away from the medial surface
    const auto s = field.evaluate(x);
    const Eigen::Vector3d y = rotation.transpose() * (x - centre);
    if (s.distance < -0.15) continue;
    const auto e = derivative_errors(field, x);
    worst_gradient = std::max(worst_gradient, e.gradient);
    worst_hessian = std::max(worst_hessian, e.hessian);
    ++checked;
    // the distance in the ellipsoid's frame equals the distance in the world
    EXPECT_NEAR(std::abs(s.distance), (y - contact::ellipsoid_closest_point(radii, y)).norm(), 1e-12);
  }
  EXPECT_GT(checked, 120);
  EXPECT_LT(worst_gradient, 1e-7);
  EXPECT_LT(worst_hessian, 1e-4);
  std::printf("ellipsoid: %d points, max |grad - FD| %.2e, max |H - FD| %.2e\n", checked, worst_gradient, worst_hessian);
  EXPECT_THROW(contact::EllipsoidDistance(centre, Eigen::Vector3d(1, 0, 1)), std::invalid_argument);
}

TEST(Placement, RotatesAboutThePivotThenTranslates) {
  contact::Placement placement;
  placement.rotation = contact::axis_angle_rotation(Eigen::Vector3d(0, 0, 5), 90.0);
  placement.translation = Eigen::Vector3d(0, 0, 1);
  const Eigen::Vector3d moved = placement.apply(Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(1, 0, 0));
  EXPECT_TRUE(moved.isApprox(Eigen::Vector3d(1, 1, 1), 1e-14)) << moved.transpose();
  EXPECT_THROW(contact::axis_angle_rotation(Eigen::Vector3d::Zero(), 10.0), std::invalid_argument);
}
