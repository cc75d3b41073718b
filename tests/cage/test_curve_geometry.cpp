// Principal axes, polynomial smoothing, the centreline and its sweep frame.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "cage/centreline.hpp"
#include "cage/polynomial_fit.hpp"
#include "cage/principal_axes.hpp"
#include "cage/sweep_frame.hpp"
#include "tests/cage/mesh_shapes.hpp"
#include "tests/cage/test_surfaces.hpp"

namespace myofem::cage {
namespace {

Eigen::Matrix3d some_rotation() {
  return (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) * Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(PrincipalAxes, AnEllipsoidsAxesComeOutInOrderOfLength) {
  // an icosphere stretched to semi-axes 4, 2, 1 and rotated
  const Eigen::Matrix3d r = some_rotation();
  embed::TriangleMesh e = testing::icosphere(3);
  for (int v = 0; v < e.num_vertices(); ++v) e.vertices.row(v) = (r * Eigen::Vector3d(4, 2, 1).cwiseProduct(e.vertices.row(v).transpose())).transpose();
  for (int v = 0; v < e.num_vertices(); ++v) e.vertices.row(v) += Eigen::RowVector3d(3, -1, 2);
  const PrincipalAxes a = principal_axes(e.vertices, e.triangles);
  EXPECT_LT((a.centre - Eigen::Vector3d(3, -1, 2)).norm(), 1e-9);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(a.axes.col(k).dot(r.col(k))), 1.0, 1e-6) << k;
  EXPECT_GT(a.variances[0], a.variances[1]);
  EXPECT_GT(a.variances[1], a.variances[2]);
  EXPECT_NEAR(a.axes.determinant(), 1.0, 1e-12);
  // the sign: each of the first two axes has its largest world component positive
  for (int k = 0; k < 2; ++k) {
    int largest;
    a.axes.col(k).cwiseAbs().maxCoeff(&largest);
    EXPECT_GT(a.axes(largest, k), 0.0);
  }
}

TEST(PrincipalAxes, DoNotDependOnTheTessellation) {
  const embed::TriangleMesh coarse = testing::spindle(6.0, 1.0, 30, 24), fine = testing::spindle(6.0, 1.0, 120, 96);
  const PrincipalAxes a = principal_axes(coarse.vertices, coarse.triangles), b = principal_axes(fine.vertices, fine.triangles);
  EXPECT_NEAR(a.axes.col(0).dot(Eigen::Vector3d::UnitZ()), 1.0, 1e-9);
  EXPECT_NEAR(a.variances[0], b.variances[0], 0.02 * b.variances[0]);
}

TEST(PolynomialFit, ReproducesAPolynomialOfItsDegreeAndWeightsItsSamples) {
  std::vector<double> x, w;
  Eigen::MatrixXd y(9, 2);
  for (int i = 0; i < 9; ++i) {
    const double t = -3.0 + 0.75 * i;
    x.push_back(t);
    w.push_back(1.0 + i);
    y.row(i) << 1.0 - 2.0 * t + 0.5 * t * t * t, 4.0;
  }
  const PolynomialFit fit(x, y, w, 3);
  EXPECT_EQ(fit.degree(), 3);
  for (double t : {-3.0, 0.1, 2.7, 4.0}) {
    EXPECT_NEAR(fit(t)[0], 1.0 - 2.0 * t + 0.5 * t * t * t, 1e-9);
    EXPECT_NEAR(fit(t)[1], 4.0, 1e-12);
  }
  // two weighted samples allow a line only
  const PolynomialFit line({0.0, 1.0, 2.0}, (Eigen::MatrixXd(3, 1) << 1.0, 3.0, 100.0).finished(), {1.0, 1.0, 0.0}, 3);
  EXPECT_EQ(line.degree(), 1);
  EXPECT_NEAR(line(2.0)[0], 5.0, 1e-12);
}

Centreline quarter_circle(double radius, int n = 65) {
  Eigen::Matrix<double, Eigen::Dynamic, 3> p(n, 3);
  for (int i = 0; i < n; ++i) {
    const double a = 0.5 * M_PI * i / (n - 1);
    p.row(i) << radius * std::cos(a), radius * std::sin(a), 0.0;
  }
  return Centreline(p);
}

TEST(Centreline, ArcLengthAndProjectionOnAnArcAndItsEndRays) {
  const Centreline c = quarter_circle(4.0);
  EXPECT_NEAR(c.length(), 2.0 * M_PI, 2e-3);  // the chords of an arc of length 2 pi
  const CurvePoint on = c.project(Eigen::Vector3d(5.0 * std::cos(0.3), 5.0 * std::sin(0.3), 0.5));
  EXPECT_NEAR(on.s, 4.0 * 0.3, 1e-2);  // the foot on a chord, not on the arc
  EXPECT_NEAR(on.distance, std::sqrt(1.25), 2e-3);
  // beyond the start, on the ray along -y from (4, 0, 0) (the first chord's
  // direction, half a chord's turn, 0.7 degrees, off the arc's tangent)
  const CurvePoint before = c.project(Eigen::Vector3d(4.5, -2.0, 0.0));
  EXPECT_NEAR(before.s, -2.0, 0.05);
  EXPECT_NEAR(before.distance, 0.5, 0.05);
  EXPECT_LT((c.position(-2.0) - Eigen::Vector3d(4.0, -2.0, 0.0)).norm(), 0.05);
  EXPECT_NEAR(c.tangent(c.length()).dot(Eigen::Vector3d(-1, 0, 0)), 1.0, 1e-3);
}

TEST(SweepFrame, TheRotationMinimisingFrameOfAPlanarCurveStaysNormalToItsPlane) {
  const SweepFrame f(quarter_circle(4.0), Eigen::Vector3d::UnitZ());
  for (double s : {0.0, 1.0, 3.3, 6.0}) {
    Eigen::Vector3d n1, n2;
    f.normals(s, n1, n2);
    EXPECT_NEAR(n1.dot(Eigen::Vector3d::UnitZ()), 1.0, 1e-9) << s;  // no turn about a planar curve
    EXPECT_NEAR(n1.dot(f.centreline().tangent(s)), 0.0, 1e-9);
    EXPECT_NEAR(n1.cross(n2).dot(f.centreline().tangent(s)), 1.0, 1e-9);  // right-handed
  }
}

TEST(SweepFrame, ATwistTurnsTheNormalsAndTubeCoordinatesRoundTrip) {
  const SweepFrame plain(quarter_circle(4.0), Eigen::Vector3d::UnitZ());
  const SweepFrame twisted = plain.twisted([](double s) { return 0.25 * s; });
  Eigen::Vector3d r1, r2, n1, n2;
  twisted.untwisted_normals(2.0, r1, r2);
  twisted.normals(2.0, n1, n2);
  EXPECT_NEAR(n1.dot(r1), std::cos(0.5), 1e-12);
  EXPECT_NEAR(n1.dot(r2), std::sin(0.5), 1e-12);
  for (const Eigen::Vector3d tube : {Eigen::Vector3d(1.5, 0.3, -0.2), Eigen::Vector3d(-0.5, 0.1, 0.4), Eigen::Vector3d(7.0, -0.3, 0.0)}) {
    const Eigen::Vector3d back = twisted.to_tube(twisted.to_world(tube));
    EXPECT_LT((back - tube).norm(), 1e-5) << tube.transpose() << " -> " << back.transpose();
  }
}

}  // namespace
}  // namespace myofem::cage
