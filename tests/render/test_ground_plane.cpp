// The ground's geometry (render/ground_plane.hpp). Properties checked: the
// shadow reach holds the projection of every point along the light, for
// slanted and vertical light and any height, and is empty when the light
// does not shine down; the strips around a hole tile the rest of the plane
// exactly (disjoint, areas add up); intersections of disjoint rectangles are
// empty.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <vector>

#include "render/ground_plane.hpp"

using namespace myofem::render;

namespace {

bool contains(const GroundRect& rect, const Eigen::Vector2d& point, double tolerance) {
  return point.x() >= rect.x0 - tolerance && point.x() <= rect.x1 + tolerance && point.y() >= rect.y0 - tolerance &&
         point.y() <= rect.y1 + tolerance;
}

Eigen::Matrix3Xf some_points() {
  Eigen::Matrix3Xf points(3, 5);
  points << 0.0f, 1.0f, -0.5f, 0.3f, 2.0f,  //
      0.0f, 0.5f, 1.5f, -1.0f, 0.2f,         //
      1.0f, 3.0f, 0.5f, 2.0f, 6.0f;
  return points;
}

}  // namespace

TEST(GroundPlane, ShadowReachHoldsEveryProjection) {
  const Eigen::Matrix3Xf points = some_points();
  for (const Eigen::Vector3d& direction : {Eigen::Vector3d(0.45, 0.6, -1.0), Eigen::Vector3d(0.0, 0.0, -2.0),
                                          Eigen::Vector3d(-3.0, 0.2, -0.5)}) {
    for (const double height : {0.0, -1.5}) {
      const GroundRect reach = shadow_reach(direction, points, height, 0.0);
      ASSERT_FALSE(reach.is_empty());
      for (Eigen::Index point = 0; point < points.cols(); ++point) {
        const Eigen::Vector3d position = points.col(point).cast<double>();
        const Eigen::Vector3d shadow = position + (height - position.z()) / direction.z() * direction;
        EXPECT_NEAR(shadow.z(), height, 1e-9);
        EXPECT_TRUE(contains(reach, shadow.head<2>(), 1e-9)) << "point " << point;
      }
      // a margin widens it on every side
      const GroundRect wider = shadow_reach(direction, points, height, 0.25);
      EXPECT_NEAR(wider.x0, reach.x0 - 0.25, 1e-12);
      EXPECT_NEAR(wider.y1, reach.y1 + 0.25, 1e-12);
    }
  }
}

TEST(GroundPlane, NoShadowReachWithoutLightFromAbove) {
  const Eigen::Matrix3Xf points = some_points();
  EXPECT_TRUE(shadow_reach({0.3, 0.2, 1.0}, points, 0.0, 0.1).is_empty());
  EXPECT_TRUE(shadow_reach({1.0, 0.0, 0.0}, points, 0.0, 0.1).is_empty());
  EXPECT_TRUE(shadow_reach({0.0, 0.0, -1.0}, Eigen::Matrix3Xf(3, 0), 0.0, 0.1).is_empty());
}

TEST(GroundPlane, StripsAroundAHoleTileTheRest) {
  const GroundRect whole{-10.0, -8.0, 12.0, 9.0};
  for (const GroundRect& hole : {GroundRect{-2.0, -1.0, 3.0, 4.0}, GroundRect{-10.0, -8.0, 0.0, 9.0},
                                 GroundRect{1.0, 2.0, 12.0, 9.0}}) {
    const std::vector<GroundRect> strips = ground_around(whole, hole);
    double area = hole.area();
    for (std::size_t first = 0; first < strips.size(); ++first) {
      EXPECT_FALSE(strips[first].is_empty());
      EXPECT_EQ(intersection(strips[first], whole).area(), strips[first].area());
      EXPECT_TRUE(intersection(strips[first], hole).is_empty());
      for (std::size_t second = first + 1; second < strips.size(); ++second) {
        EXPECT_TRUE(intersection(strips[first], strips[second]).is_empty());
      }
      area += strips[first].area();
    }
    EXPECT_NEAR(area, whole.area(), 1e-9);
  }
  // no hole: the whole plane; nothing to tile: nothing
  ASSERT_EQ(ground_around(whole, GroundRect{}).size(), 1u);
  EXPECT_EQ(ground_around(whole, GroundRect{}).front().area(), whole.area());
  EXPECT_TRUE(ground_around(GroundRect{}, GroundRect{}).empty());
}

TEST(GroundPlane, DisjointRectanglesDoNotIntersect) {
  EXPECT_TRUE(intersection({0.0, 0.0, 1.0, 1.0}, {2.0, 0.0, 3.0, 1.0}).is_empty());
  EXPECT_NEAR(intersection({0.0, 0.0, 2.0, 2.0}, {1.0, 1.0, 3.0, 3.0}).area(), 1.0, 1e-12);
}
