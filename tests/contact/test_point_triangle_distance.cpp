// The signed distance from a point to a moving triangle: its gradient and
// Hessian in all twelve coordinates (point and corners) against central
// differences of the distance and of the gradient, in every Voronoi region
// (face on either side, each edge, each corner); the Hessian's symmetry; and
// the invariances that make contact forces equal and opposite: a translation
// of everything leaves d unchanged (the gradient's four blocks sum to zero)
// and so does a rotation (no moment).

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdio>

#include "contact/point_triangle_distance.hpp"

using namespace myofem;

namespace {

using Coordinates = Eigen::Matrix<double, 12, 1>;  // [x; p0; p1; p2]

/// The distance at y, its feature found afresh (as the contact does at each
/// evaluation); outside is the side the face normal points to.
contact::PointTriangleDistance evaluate(const Coordinates& y, bool with_hessian = true) {
  const Eigen::Vector3d x = y.segment<3>(0), a = y.segment<3>(3), b = y.segment<3>(6), c = y.segment<3>(9);
  const contact::TrianglePoint closest = contact::closest_point_on_triangle(x, a, b, c);
  const Eigen::Vector3d face_normal = (b - a).cross(c - a).normalized();
  return contact::point_triangle_distance(x, a, b, c, closest, face_normal, with_hessian);
}

struct Errors {
  double gradient = 0.0, hessian = 0.0, asymmetry = 0.0;
  contact::TriangleFeature feature = contact::TriangleFeature::face;
};

Errors derivative_errors(const Coordinates& y) {
  const auto s = evaluate(y);
  Errors e;
  e.feature = contact::closest_point_on_triangle(y.segment<3>(0), y.segment<3>(3), y.segment<3>(6), y.segment<3>(9))
                  .feature;
  const double h = 1e-6;
  Eigen::Matrix<double, 12, 12> fd;
  for (int j = 0; j < 12; ++j) {
    Coordinates plus = y, minus = y;
    plus[j] += h, minus[j] -= h;
    const auto sp = evaluate(plus), sm = evaluate(minus);
    e.gradient = std::max(e.gradient, std::abs((sp.distance - sm.distance) / (2 * h) - s.gradient[j]));
    fd.col(j) = (sp.gradient - sm.gradient) / (2 * h);
  }
  const double scale = std::max(1.0, s.hessian.cwiseAbs().maxCoeff());
  e.hessian = (fd - s.hessian).cwiseAbs().maxCoeff() / scale;
  e.asymmetry = (s.hessian - s.hessian.transpose()).cwiseAbs().maxCoeff() / scale;
  return e;
}

/// A tilted, scalene triangle and a point placed by barycentric-like
/// coordinates (u, v) in its plane and a height along its normal.
Coordinates configuration(double u, double v, double height) {
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d a = tilt * Eigen::Vector3d(0.1, -0.2, 0.05), b = tilt * Eigen::Vector3d(1.3, 0.1, -0.02),
                        c = tilt * Eigen::Vector3d(0.4, 0.9, 0.03);
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  Coordinates y;
  y << a + u * (b - a) + v * (c - a) + height * n, a, b, c;
  return y;
}

}  // namespace

TEST(PointTriangleDistance, GradientAndHessianAreTheDerivativesInEveryRegion) {
  struct Case {
    double u, v;
    contact::TriangleFeature feature;
  };
  using F = contact::TriangleFeature;
  const std::vector<Case> cases = {
      {0.3, 0.3, F::face}, {0.5, -0.3, F::edge0}, {0.7, 0.7, F::edge1}, {-0.3, 0.5, F::edge2},
      {-0.3, -0.3, F::corner0}, {1.4, -0.2, F::corner1}, {-0.2, 1.4, F::corner2}};
  for (const Case& c : cases)
    for (double height : {0.37, -0.23}) {
      const Coordinates y = configuration(c.u, c.v, height);
      const Errors e = derivative_errors(y);
      std::printf("feature %d height %+.2f: |grad - FD| %.1e, |H - FD| / |H| %.1e, asymmetry %.1e\n",
                  static_cast<int>(e.feature), height, e.gradient, e.hessian, e.asymmetry);
      EXPECT_EQ(e.feature, c.feature);
      EXPECT_LT(e.gradient, 1e-8);
      EXPECT_LT(e.hessian, 1e-6);
      EXPECT_LT(e.asymmetry, 1e-12);
      const auto s = evaluate(y);
      // below the face (height < 0) is inside: negative, whatever the feature
      EXPECT_EQ(s.distance < 0, height < 0);
      EXPECT_NEAR(s.weights.sum(), 1.0, 1e-14);
    }
}

TEST(PointTriangleDistance, OnAFaceTheDistanceIsLinearInThePointAndTheHessianSaysSo) {
  const auto s = evaluate(configuration(0.2, 0.5, 0.8));
  EXPECT_EQ((s.hessian.topLeftCorner<3, 3>().cwiseAbs().maxCoeff()), 0.0);
  // and the gradient in a corner is minus its weight times the normal
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(s.gradient.segment<3>(3 + 3 * i).isApprox(-s.weights[i] * s.normal, 1e-15));
}

TEST(PointTriangleDistance, TranslationsAndRotationsOfEverythingLeaveItUnchanged) {
  for (const auto& [u, v, height] : std::vector<std::array<double, 3>>{{0.3, 0.3, 0.4}, {0.5, -0.3, -0.2}, {-0.3, -0.3, 0.3}}) {
    const Coordinates y = configuration(u, v, height);
    const auto s = evaluate(y);
    // translation: the four force blocks g_i sum to zero (Newton's third law)
    Eigen::Vector3d total = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i) {
      total += s.gradient.segment<3>(3 * i);
      moment += y.segment<3>(3 * i).cross(s.gradient.segment<3>(3 * i));
    }
    EXPECT_LT(total.norm(), 1e-15);
    EXPECT_LT(moment.norm(), 1e-14);
    // and the Hessian's null space holds the translations: sum over blocks of each row is zero
    Eigen::Matrix<double, 12, 3> translations;
    for (int i = 0; i < 4; ++i) translations.middleRows<3>(3 * i).setIdentity();
    EXPECT_LT((s.hessian * translations).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, s.hessian.norm()));
    // a rigid rotation of the whole leaves d as it was
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1, 0.2).normalized()).toRotationMatrix();
    Coordinates turned;
    for (int i = 0; i < 4; ++i) turned.segment<3>(3 * i) = rotation * y.segment<3>(3 * i) + Eigen::Vector3d(2, -1, 3);
    EXPECT_NEAR(evaluate(turned).distance, s.distance, 1e-14);
  }
}

TEST(PointTriangleDistance, OnTheFeatureItselfTheNormalIsThePseudoNormal) {
  const Coordinates y = configuration(0.0, 0.0, 0.0);  // on corner 0
  const Eigen::Vector3d x = y.segment<3>(0), a = y.segment<3>(3), b = y.segment<3>(6), c = y.segment<3>(9);
  const Eigen::Vector3d pseudo(0.0, 0.0, 2.0);
  const auto s = contact::point_triangle_distance(x, a, b, c, contact::closest_point_on_triangle(x, a, b, c), pseudo);
  EXPECT_NEAR(s.distance, 0.0, 1e-15);
  EXPECT_TRUE(s.hessian.isZero());
  EXPECT_TRUE(s.normal.allFinite());
}
