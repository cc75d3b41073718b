// The generalised winding number against its defining properties.

#include <gtest/gtest.h>

#include <random>

#include "cage/winding_number.hpp"
#include "tests/cage/mesh_shapes.hpp"

namespace myofem::cage {
namespace {

TEST(WindingNumber, TriangleSeenFromBehindIsPositiveAndAnEighthOfTheSphereForAnOctant) {
  // the octant triangle (e_x, e_y, e_z) subtends 1/8 of the sphere from the origin
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  EXPECT_NEAR(triangle_winding_number(o, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()),
              1.0 / 8.0, 1e-14);
  EXPECT_NEAR(triangle_winding_number(o, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()),
              -1.0 / 8.0, 1e-14);
}

TEST(WindingNumber, ClosedSurfaceIsOneInsideAndZeroOutside) {
  const embed::TriangleMesh sphere = testing::icosphere(3, 2.0, Eigen::Vector3d(1, -2, 3));
  const WindingNumber w(sphere.vertices, sphere.triangles);
  EXPECT_NEAR(w.exact(Eigen::Vector3d(1, -2, 3)), 1.0, 1e-12);
  EXPECT_NEAR(w.exact(Eigen::Vector3d(2.5, -2, 3)), 1.0, 1e-12);
  EXPECT_NEAR(w.exact(Eigen::Vector3d(1, -2, 6)), 0.0, 1e-12);
  EXPECT_TRUE(w.inside(Eigen::Vector3d(1.9, -1.1, 3.0)));
  EXPECT_FALSE(w.inside(Eigen::Vector3d(3.5, -2, 3)));
}

TEST(WindingNumber, TheHierarchyAgreesWithTheExactSum) {
  const embed::TriangleMesh sphere = testing::icosphere(4);  // 5120 triangles
  const WindingNumber w(sphere.vertices, sphere.triangles);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  double worst = 0.0, sum = 0.0;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
    const double error = std::abs(w(p) - w.exact(p));
    worst = std::max(worst, error);
    sum += error;
    // where it matters, the inside test: the same answer off the surface
    if (std::abs(p.norm() - 1.0) > 0.01) EXPECT_EQ(w.inside(p), w.exact(p) > 0.5) << p.transpose();
  }
  EXPECT_LT(worst, 0.1);  // far below the 1/2 that decides inside
  EXPECT_LT(sum / n, 0.005);
}

TEST(WindingNumber, ASmallHoleLeavesTheInsideInside) {
  // Jacobson et al.'s point: a missing triangle changes w only near the hole
  const embed::TriangleMesh sphere = testing::without_triangle(testing::icosphere(2), 0);
  const WindingNumber w(sphere.vertices, sphere.triangles);
  EXPECT_GT(w(Eigen::Vector3d::Zero()), 0.95);
  EXPECT_LT(w(Eigen::Vector3d(0, 0, 3)), 0.05);
}

TEST(WindingNumber, AnOpenHemisphereGivesAboutAHalfAtItsCentre) {
  embed::TriangleMesh sphere = testing::icosphere(3);
  std::vector<int> keep;
  for (int t = 0; t < sphere.num_triangles(); ++t) {
    double z = 0.0;
    for (int k = 0; k < 3; ++k) z += sphere.vertices(sphere.triangles(t, k), 2);
    if (z > 0.0) keep.push_back(t);
  }
  embed::SurfaceTriangles upper(static_cast<Eigen::Index>(keep.size()), 3);
  for (std::size_t i = 0; i < keep.size(); ++i) upper.row(static_cast<Eigen::Index>(i)) = sphere.triangles.row(keep[i]);
  const WindingNumber w(sphere.vertices, upper);
  EXPECT_NEAR(w.exact(Eigen::Vector3d::Zero()), 0.5, 0.05);
}

}  // namespace
}  // namespace myofem::cage
