// Point location kernels: Newton inversion of the isoparametric map returns the
// natural coordinates a point was made from (inside, on faces and just outside
// a curved element); the closest point of a brick is the clamped projection;
// element bounds contain bulging elements; the AABB tree finds the same
// elements as a brute-force scan.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "embed/element_tree.hpp"
#include "embed/point_location.hpp"
#include "fem/box_mesh.hpp"

namespace embed = myofem::embed;
namespace fem = myofem::fem;
namespace hex20 = myofem::fem::hex20;

namespace {

// the brick [0, 2] x [0, 1] x [0, 3]
hex20::NodeCoords brick() {
  hex20::NodeCoords coords;
  for (int i = 0; i < hex20::num_nodes; ++i)
    for (int k = 0; k < 3; ++k)
      coords(i, k) = 0.5 * (1.0 + hex20::natural_coords[i][k]) * (k == 0 ? 2.0 : k == 1 ? 1.0 : 3.0);
  return coords;
}

// a brick with its mid-edge nodes pushed out and sideways: curved faces that bulge
hex20::NodeCoords bulging_element() {
  hex20::NodeCoords coords = brick();
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const auto& edge : hex20::edges) {
    Eigen::RowVector3d centre(1.0, 0.5, 1.5);
    const Eigen::RowVector3d out = (coords.row(edge.mid) - centre).normalized();
    coords.row(edge.mid) += 0.25 * out + 0.05 * Eigen::RowVector3d(unit(rng), unit(rng), unit(rng));
  }
  return coords;
}

}  // namespace

TEST(PointLocation, NewtonInvertsCurvedElement) {
  const hex20::NodeCoords coords = bulging_element();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    Eigen::Vector3d xi(unit(rng), unit(rng), unit(rng));
    if (i % 4 == 1) xi[i % 3] = 1.0;       // on a face
    if (i % 4 == 2) xi[i % 3] = -1.06;     // just outside
    const Eigen::Vector3d point = embed::map_to_element(coords, xi);
    const embed::NaturalPoint found = embed::invert_isoparametric_map(coords, point);
    ASSERT_TRUE(found.converged) << i;
    EXPECT_LT((found.xi - xi).norm(), 1e-10) << i;
    EXPECT_LT(found.residual, 1e-11);
    EXPECT_LE(found.num_iterations, 12);
  }
}

TEST(PointLocation, BrickInvertsInOneStep) {
  const Eigen::Vector3d point(0.3, 0.9, 2.5);
  const embed::NaturalPoint found = embed::invert_isoparametric_map(brick(), point);
  EXPECT_TRUE(found.converged);
  EXPECT_LE(found.num_iterations, 1);
  EXPECT_LT((found.xi - Eigen::Vector3d(-0.7, 0.8, 2.0 / 3.0)).norm(), 1e-14);
  EXPECT_TRUE(embed::in_reference_cube(found.xi));
  EXPECT_FALSE(embed::in_reference_cube(Eigen::Vector3d(0.0, 1.0 + 1e-8, 0.0)));
  EXPECT_TRUE(embed::in_reference_cube(Eigen::Vector3d(0.0, 1.0 + 1e-10, 0.0)));
}

TEST(PointLocation, ClosestPointOfBrickIsTheClampedProjection) {
  const hex20::NodeCoords coords = brick();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> spread(-2.0, 5.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d point(spread(rng), spread(rng), spread(rng));
    const Eigen::Vector3d projection =
        point.cwiseMax(Eigen::Vector3d::Zero()).cwiseMin(Eigen::Vector3d(2.0, 1.0, 3.0));
    const embed::ClosestPoint closest = embed::closest_point_in_element(coords, point);
    EXPECT_NEAR(closest.distance, (point - projection).norm(), 1e-10) << i;
    EXPECT_LT((embed::map_to_element(coords, closest.xi) - projection).norm(), 1e-10);
    EXPECT_TRUE(embed::in_reference_cube(closest.xi, 0.0));
  }
}

TEST(PointLocation, ElementBoundsContainBulgingElement) {
  const hex20::NodeCoords coords = bulging_element();
  const Eigen::AlignedBox3d box = embed::element_bounds(coords, 0.0);
  // the box of the nodes alone misses the bulge; the Bernstein box does not
  Eigen::AlignedBox3d node_box;
  for (int i = 0; i < hex20::num_nodes; ++i) node_box.extend(coords.row(i).transpose().eval());
  bool bulges_past_nodes = false;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    Eigen::Vector3d xi(unit(rng), unit(rng), unit(rng));
    xi[i % 3] = (i % 2 == 0) ? 1.0 : -1.0;
    const Eigen::Vector3d x = embed::map_to_element(coords, xi);
    EXPECT_TRUE(box.contains(x)) << i;
    bulges_past_nodes = bulges_past_nodes || !node_box.contains(x);
  }
  EXPECT_TRUE(bulges_past_nodes);
}

TEST(PointLocation, TreeAgreesWithBruteForce) {
  fem::Mesh mesh = fem::generate_box({1.0, 2.0, 3.0}, {3, 4, 5});
  std::vector<Eigen::AlignedBox3d> boxes;
  for (int e = 0; e < mesh.num_elements(); ++e) boxes.push_back(embed::element_bounds(mesh.element_coords(e)));
  const embed::ElementTree tree(boxes);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> spread(-0.5, 3.5);
  std::vector<int> found;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d point(spread(rng), spread(rng), spread(rng));
    tree.elements_containing(point, found);
    std::vector<int> expected;
    for (int e = 0; e < mesh.num_elements(); ++e)
      if (boxes[e].contains(point)) expected.push_back(e);
    EXPECT_EQ(found, expected) << i;

    // nearest by box distance, against a scan
    double best = 0.0;
    const int nearest = tree.nearest_element(
        point, [&](int e) { return std::sqrt(boxes[e].squaredExteriorDistance(point)); }, best);
    double scan_best = std::numeric_limits<double>::infinity();
    int scan_nearest = -1;
    for (int e = 0; e < mesh.num_elements(); ++e) {
      const double d = std::sqrt(boxes[e].squaredExteriorDistance(point));
      if (d < scan_best) {
        scan_best = d;
        scan_nearest = e;
      }
    }
    EXPECT_DOUBLE_EQ(best, scan_best);
    EXPECT_EQ(nearest, scan_nearest) << i;
  }
}

TEST(PointLocation, LocatorFindsElementOrNearest) {
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 1.0}, {2, 2, 2});
  const embed::PointLocator locator(mesh);
  EXPECT_EQ(locator.num_elements(), 8);

  // a shared node: the lowest-numbered element holding it
  const embed::MeshLocation centre = locator.locate({0.5, 0.5, 0.5}, 0.0);
  EXPECT_TRUE(centre.inside);
  EXPECT_EQ(centre.element, 0);
  EXPECT_EQ(centre.distance, 0.0);

  // just outside x = 1: extrapolated within the radius, clamped beyond it
  const embed::MeshLocation near = locator.locate({1.03, 0.2, 0.7}, 0.05);
  EXPECT_FALSE(near.inside);
  EXPECT_TRUE(near.exact);
  EXPECT_NEAR(near.distance, 0.03, 1e-12);
  EXPECT_NEAR(near.xi[0], 1.12, 1e-12);
  const embed::MeshLocation far = locator.locate({1.3, 0.2, 0.7}, 0.05);
  EXPECT_FALSE(far.exact);
  EXPECT_NEAR(far.distance, 0.3, 1e-12);
  EXPECT_NEAR(far.xi[0], 1.0, 1e-12);
}
