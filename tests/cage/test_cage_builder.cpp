// The whole cage on surfaces of known geometry, against independent references:
// closed-form volumes and directions, the arc a banana bends along, the turn of
// a twisted section, rigid motions and units.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "cage/cage_builder.hpp"
#include "cage/element_quality.hpp"
#include "embed/point_location.hpp"
#include "tests/cage/mesh_shapes.hpp"
#include "tests/cage/test_surfaces.hpp"
#include "util/errors.hpp"

namespace myofem::cage {
namespace {

constexpr double degree = M_PI / 180.0;

/// Every vertex inside an element, by the embedding's own search (not the
/// cage's); a vertex on a face, found at a rounding error's distance from it,
/// counts as inside.
int vertices_outside(const Cage& cage, const embed::TriangleMesh& surface) {
  const embed::PointLocator locator(cage.mesh);
  int outside = 0;
  for (int v = 0; v < surface.num_vertices(); ++v) {
    const embed::MeshLocation at = locator.locate(surface.vertices.row(v).transpose(), 0.0);
    outside += at.inside || at.distance < 1e-12 * cage.length ? 0 : 1;
  }
  return outside;
}

/// The direction of element e's fibers at its centre: dx/dzeta.
Eigen::Vector3d fiber_direction(const fem::Mesh& mesh, int e) {
  fem::hex20::ShapeGradients g;
  fem::hex20::shape_gradients(Eigen::Vector3d::Zero(), g);
  return (mesh.element_coords(e).transpose() * g).col(2).normalized();
}

Eigen::Vector3d element_centre(const fem::Mesh& mesh, int e) {
  fem::hex20::ShapeValues n;
  fem::hex20::shape_functions(Eigen::Vector3d::Zero(), n);
  return mesh.element_coords(e).transpose() * n;
}

void expect_a_good_cage(const Cage& cage, const embed::TriangleMesh& surface, double max_ratio) {
  EXPECT_EQ(cage.num_outside, 0);
  EXPECT_EQ(vertices_outside(cage, surface), 0);
  EXPECT_GT(cage.min_jacobian, 0.0);
  EXPECT_GT(cage.worst_scaled_jacobian, 0.25);
  EXPECT_GE(cage.cage_volume, cage.surface_volume);
  EXPECT_LE(cage.cage_volume, max_ratio * cage.surface_volume);
}

TEST(CageBuilder, AStraightSpindleHoldsItsClosedFormVolumeWithFibersAlongItsAxis) {
  const double length = 6.0, radius = 1.0;
  const embed::TriangleMesh spindle = testing::spindle(length, radius, 80, 64);
  const Cage cage = build_cage(spindle, "spindle.obj");
  // the surface's volume: pi R^2 L / 2, less the tessellation's chords
  EXPECT_NEAR(cage.surface_volume, M_PI * radius * radius * length / 2.0, 0.01 * cage.surface_volume);
  expect_a_good_cage(cage, spindle, 1.6);
  // the fibers of a spindle converge with its taper: through (x, y, z) along
  // (x r'/r, y r'/r, 1), r(z) = R sin(pi z / L)
  for (int e = 0; e < cage.mesh.num_elements(); ++e) {
    const Eigen::Vector3d c = element_centre(cage.mesh, e);
    const double r = radius * std::sin(M_PI * c.z() / length), dr = radius * M_PI / length * std::cos(M_PI * c.z() / length);
    const Eigen::Vector3d expected = Eigen::Vector3d(c.x() * dr / r, c.y() * dr / r, 1.0).normalized();
    const double angle = std::acos(std::min(1.0, fiber_direction(cage.mesh, e).dot(expected)));
    // within a few degrees; more at the tips, where the cage keeps a least section
    EXPECT_LT(angle, (c.z() > 0.2 * length && c.z() < 0.8 * length ? 3.0 : 8.0) * degree) << e << " at z = " << c.z();
  }
  // and along the axis on average over each layer of bricks
  const int per_layer = cage.bricks[0] * cage.bricks[1];
  for (int layer = 0; layer < cage.bricks[2]; ++layer) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int e = layer * per_layer; e < (layer + 1) * per_layer; ++e) mean += fiber_direction(cage.mesh, e);
    EXPECT_GT(mean.normalized().z(), std::cos(0.5 * degree)) << layer;
  }
  // ORIGIN at the end the axis's largest component grows toward (+z), INSERTION at z = 0
  for (int n : *cage.mesh.find_node_set("ORIGIN")) EXPECT_GT(cage.mesh.nodes(n, 2), length - 0.1);
  for (int n : *cage.mesh.find_node_set("INSERTION")) EXPECT_LT(cage.mesh.nodes(n, 2), 0.1);
  EXPECT_NEAR(cage.surface_length, length, 0.01);
  EXPECT_GT(cage.origin_direction.z(), 0.999);
}

TEST(CageBuilder, ABananasFibersFollowItsArc) {
  const double bend = 6.0;
  const embed::TriangleMesh banana = testing::banana(bend, M_PI / 2.0, 1.0);
  const Cage cage = build_cage(banana, "banana.obj");
  expect_a_good_cage(cage, banana, 1.8);
  // each layer of bricks' mean fiber direction (the taper's convergence
  // cancels across a layer) along the arc's tangent at the layer's centre,
  // normal to the radius in the x-y plane
  const int per_layer = cage.bricks[0] * cage.bricks[1];
  double worst = 0.0;
  for (int layer = 0; layer < cage.bricks[2]; ++layer) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero(), centre = Eigen::Vector3d::Zero();
    for (int e = layer * per_layer; e < (layer + 1) * per_layer; ++e) {
      mean += fiber_direction(cage.mesh, e);
      centre += element_centre(cage.mesh, e) / per_layer;
    }
    const Eigen::Vector3d tangent = Eigen::Vector3d(-centre.y(), centre.x(), 0.0).normalized();
    worst = std::max(worst, std::acos(std::min(1.0, std::abs(mean.normalized().dot(tangent)))));
  }
  EXPECT_LT(worst, 3.0 * degree);
}

TEST(CageBuilder, ATwistedEllipsesBricksTurnWithIt) {
  const double twist = M_PI / 2.0, length = 10.0;
  const embed::TriangleMesh tube = testing::twisted_ellipse(twist, length);
  const Cage cage = build_cage(tube, "twisted.obj");
  expect_a_good_cage(cage, tube, 1.6);
  EXPECT_GT(cage.bricks[0], cage.bricks[1]);  // more bricks across the width
  // each level's first axis along the ellipse's major axis there (the tube's
  // frame: major axis at angle twist t from +x about z)
  for (std::size_t j = 0; j < cage.lattice.level_s.size(); ++j) {
    const double s = cage.lattice.level_s[j];
    const double t = cage.frame.centreline().position(s).z() / length;
    if (t < 0.15 || t > 0.85) continue;  // the tips are round
    Eigen::Vector3d n1, n2;
    cage.frame.normals(s, n1, n2);
    const Eigen::Vector3d major(std::cos(twist * t), std::sin(twist * t), 0.0);
    EXPECT_GT(std::abs(n1.dot(major)), std::cos(6.0 * degree)) << "t = " << t;
  }
}

TEST(CageBuilder, AFlatFanGetsItsBricksAcrossItsWidth) {
  const embed::TriangleMesh fan = testing::flat_fan(7.0, 8.0);
  const Cage cage = build_cage(fan, "fan.obj");
  expect_a_good_cage(cage, fan, 2.0);
  EXPECT_EQ(cage.bricks[1], 1);
  EXPECT_GE(cage.bricks[0], 2);
  Eigen::Vector3d n1, n2;
  cage.frame.normals(cage.lattice.level_s[cage.lattice.level_s.size() / 2], n1, n2);
  EXPECT_GT(std::abs(n1.x()), 0.99);  // the width runs along x
}

TEST(CageBuilder, TheSameSurfaceMovedAndInMillimetresGivesTheSameCageMoved) {
  const embed::TriangleMesh banana = testing::banana(5.0, 1.2, 0.8);
  const Cage a = build_cage(banana, "banana.obj");
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -1.0, 0.5).normalized())).toRotationMatrix();
  const Eigen::Vector3d offset(120.0, -45.0, 3.0);  // mm
  // in mm, as a file would be, then read with --unit mm (x 0.1)
  const embed::TriangleMesh moved_mm = testing::transformed(banana, r, offset, 10.0);
  const Cage b = build_cage(testing::transformed(moved_mm, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 0.1),
                            "banana_mm.stl");
  ASSERT_EQ(a.mesh.num_nodes(), b.mesh.num_nodes());
  ASSERT_EQ(a.bricks, b.bricks);
  EXPECT_NEAR(a.cage_volume, b.cage_volume, 1e-4 * a.cage_volume);
  // every node of b, moved back, lies on a node of a (the numbering may run the other way)
  double worst = 0.0;
  for (int n = 0; n < b.mesh.num_nodes(); ++n) {
    const Eigen::Vector3d back = r.transpose() * (b.mesh.nodes.row(n).transpose() - 0.1 * offset);
    double nearest = INFINITY;
    for (int m = 0; m < a.mesh.num_nodes(); ++m) nearest = std::min(nearest, (a.mesh.nodes.row(m).transpose() - back).norm());
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 1e-3 * a.length);  // the winding-number tree is not rotation-invariant: its sampling moves by this much
  // twice as large: twice the cage
  const Cage c = build_cage(testing::transformed(banana, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 2.0), "big.obj");
  ASSERT_EQ(c.mesh.num_nodes(), a.mesh.num_nodes());
  EXPECT_LT((c.mesh.nodes - 2.0 * a.mesh.nodes).cwiseAbs().maxCoeff(), 1e-6 * c.length);
}

TEST(CageBuilder, AMissingTriangleIsAWarningAndTheCageStillHoldsEveryVertex) {
  const embed::TriangleMesh holed = testing::without_triangle(testing::spindle(), 1234);
  const Cage cage = build_cage(holed, "holed.obj");
  EXPECT_EQ(cage.num_holes, 1);
  ASSERT_FALSE(cage.warnings.empty());
  EXPECT_NE(cage.warnings[0].find("small hole"), std::string::npos);
  expect_a_good_cage(cage, holed, 1.6);
}

TEST(CageBuilder, RefusesSheetsAndOpenTubes) {
  EXPECT_THROW(build_cage(testing::sheet(), "sheet.obj"), InputError);
  embed::TriangleMesh tube = testing::tube_surface([](double t) { return Eigen::Vector3d(0.0, 0.0, 8.0 * t); },
                                                   [](double) { return testing::TubeSection{1.0, 1.0}; }, 16, 24,
                                                   Eigen::Vector3d::UnitX());
  tube.triangles.conservativeResize(tube.num_triangles() - 2 * 24, 3);
  EXPECT_THROW(build_cage(tube, "tube.obj"), InputError);
}

TEST(CageBuilder, GivenBricksAreUsed) {
  CageOptions options;
  options.bricks = Eigen::Vector3i(3, 2, 5);
  const Cage cage = build_cage(testing::spindle(), "spindle.obj", options);
  EXPECT_EQ(cage.mesh.num_elements(), 30);
  EXPECT_EQ(cage.bricks, Eigen::Vector3i(3, 2, 5));
}

TEST(CageBuilder, DefaultBricksFollowTheShape) {
  EXPECT_EQ(default_bricks(6.0, 1.0, 1.0), Eigen::Vector3i(2, 2, 6));
  EXPECT_EQ(default_bricks(6.0, 2.0, 1.0), Eigen::Vector3i(2, 1, 4));
  EXPECT_EQ(default_bricks(30.0, 3.0, 0.5), Eigen::Vector3i(3, 1, 8));
  EXPECT_EQ(default_bricks(2.0, 2.0, 2.0), Eigen::Vector3i(2, 2, 4));
}

}  // namespace
}  // namespace myofem::cage
