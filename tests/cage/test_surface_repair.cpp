// Welding, orientation, holes and the refusals of close_surface.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "cage/closed_surface.hpp"
#include "cage/consistent_orientation.hpp"
#include "cage/surface_holes.hpp"
#include "cage/vertex_welding.hpp"
#include "tests/cage/mesh_shapes.hpp"
#include "tests/cage/test_surfaces.hpp"
#include "util/errors.hpp"

namespace myofem::cage {
namespace {

/// Every edge used twice, in opposite directions.
bool consistently_wound(const embed::SurfaceTriangles& triangles) {
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) ++directed[{triangles(t, k), triangles(t, (k + 1) % 3)}];
  for (const auto& [edge, count] : directed)
    if (count != 1 || directed.count({edge.second, edge.first}) == 0) return false;
  return true;
}

double volume(const embed::SurfaceVertices& v, const embed::SurfaceTriangles& t) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < t.rows(); ++i)
    sum += v.row(t(i, 0)).dot(v.row(t(i, 1)).cross(v.row(t(i, 2)))) / 6.0;
  return sum;
}

/// A triangle soup: every triangle its own three vertices, as an STL stores it.
embed::TriangleMesh soup(const embed::TriangleMesh& mesh, double jitter = 0.0) {
  embed::TriangleMesh out;
  out.vertices.resize(3 * mesh.num_triangles(), 3);
  out.triangles.resize(mesh.num_triangles(), 3);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> noise(-jitter, jitter);
  for (int t = 0; t < mesh.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      out.vertices.row(3 * t + k) = mesh.vertices.row(mesh.triangles(t, k));
      for (int d = 0; d < 3; ++d) out.vertices(3 * t + k, d) += noise(random);
      out.triangles(t, k) = 3 * t + k;
    }
  return out;
}

TEST(VertexWelding, ASoupBecomesTheIndexedSurface) {
  const embed::TriangleMesh sphere = testing::icosphere(2);
  for (double jitter : {0.0, 1e-9}) {
    const embed::TriangleMesh stl = soup(sphere, jitter);
    const WeldedSurface welded = weld_vertices(stl.vertices, stl.triangles, jitter > 0.0 ? 1e-7 : 0.0);
    EXPECT_EQ(welded.vertices.rows(), sphere.vertices.rows());
    EXPECT_EQ(welded.triangles.rows(), sphere.triangles.rows());
    EXPECT_EQ(welded.num_merged_vertices, stl.num_vertices() - sphere.num_vertices());
    EXPECT_TRUE(consistently_wound(welded.triangles));
  }
}

TEST(VertexWelding, CollapsedAndRepeatedTrianglesAreDropped) {
  embed::SurfaceVertices v(4, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1e-12, 0, 0;
  embed::SurfaceTriangles t(4, 3);
  t << 0, 1, 2,   // kept
      1, 2, 0,    // the same three vertices: dropped
      0, 3, 2,    // vertex 3 welds onto 0: collapsed
      2, 1, 0;    // the opposite copy of the first: dropped as well
  const WeldedSurface welded = weld_vertices(v, t, 1e-9);
  EXPECT_EQ(welded.vertices.rows(), 3);
  ASSERT_EQ(welded.triangles.rows(), 1);
  EXPECT_EQ(welded.num_dropped_triangles, 3);
}

TEST(ConsistentOrientation, RandomlyFlippedTrianglesAreTurnedBack) {
  embed::TriangleMesh sphere = testing::icosphere(3);
  std::mt19937 random(11);
  int flipped = 0;
  for (int t = 0; t < sphere.num_triangles(); ++t)
    if (random() % 3 == 0) {
      std::swap(sphere.triangles(t, 1), sphere.triangles(t, 2));
      ++flipped;
    }
  ASSERT_GT(flipped, 100);
  const Orientation o = orient_consistently(sphere.triangles, sphere.num_vertices());
  EXPECT_EQ(o.num_pieces, 1);
  EXPECT_EQ(o.num_conflicts, 0);
  EXPECT_TRUE(consistently_wound(sphere.triangles));
  // consistent, but which way round is the first triangle's choice
  EXPECT_NEAR(std::abs(volume(sphere.vertices, sphere.triangles)), 4.0 / 3.0 * M_PI, 0.1);
}

TEST(ConsistentOrientation, SeparatePiecesAreNumberedApart) {
  embed::TriangleMesh a = testing::icosphere(1), b = testing::icosphere(1, 1.0, Eigen::Vector3d(5, 0, 0));
  embed::TriangleMesh both;
  both.vertices.resize(a.num_vertices() + b.num_vertices(), 3);
  both.vertices << a.vertices, b.vertices;
  both.triangles.resize(a.num_triangles() + b.num_triangles(), 3);
  both.triangles << a.triangles, (b.triangles.array() + a.num_vertices()).matrix();
  const Orientation o = orient_consistently(both.triangles, both.num_vertices());
  EXPECT_EQ(o.num_pieces, 2);
  EXPECT_EQ(o.piece.front(), 0);
  EXPECT_EQ(o.piece.back(), 1);
}

TEST(SurfaceHoles, AMissingTriangleIsOneHoleOfThreeEdgesThatItsFanCloses) {
  const embed::TriangleMesh sphere = testing::icosphere(2);
  const embed::TriangleMesh open = testing::without_triangle(sphere, 5);
  const std::vector<Hole> holes = find_holes(open.vertices, open.triangles);
  ASSERT_EQ(holes.size(), 1u);
  EXPECT_EQ(holes[0].loop.size(), 3u);
  const Eigen::Vector3d a = sphere.vertices.row(sphere.triangles(5, 0)), b = sphere.vertices.row(sphere.triangles(5, 1)),
                        c = sphere.vertices.row(sphere.triangles(5, 2));
  EXPECT_NEAR(holes[0].area, 0.5 * (b - a).cross(c - a).norm(), 1e-12);
  embed::SurfaceVertices v = open.vertices;
  const embed::SurfaceTriangles fans = close_holes(v, holes);
  embed::SurfaceTriangles closed(open.num_triangles() + fans.rows(), 3);
  closed << open.triangles, fans;
  EXPECT_TRUE(consistently_wound(closed));
  EXPECT_NEAR(volume(v, closed), volume(sphere.vertices, sphere.triangles), 1e-12);
}

TEST(ClosedSurface, AnInsideOutSoupIsWeldedAndTurnedOutward) {
  const embed::TriangleMesh original = testing::icosphere(2, 1.5);
  embed::TriangleMesh sphere = soup(original);
  for (int t = 0; t < sphere.num_triangles(); ++t) std::swap(sphere.triangles(t, 1), sphere.triangles(t, 2));
  const ClosedSurface closed = close_surface(sphere, "inside_out.stl");
  EXPECT_NEAR(closed.volume, volume(original.vertices, original.triangles), 1e-12);
  EXPECT_GT(closed.volume, 0.0);
  EXPECT_EQ(closed.num_holes, 0);
  EXPECT_TRUE(closed.warnings.empty()) << closed.warnings.front();
  EXPECT_GT((*closed.winding)(Eigen::Vector3d::Zero()), 0.99);
}

TEST(ClosedSurface, ASmallHoleIsAWarningNotARefusal) {
  const ClosedSurface closed = close_surface(testing::without_triangle(testing::spindle(), 100), "holed.obj");
  EXPECT_EQ(closed.num_holes, 1);
  ASSERT_EQ(closed.warnings.size(), 1u);
  EXPECT_NE(closed.warnings[0].find("small hole"), std::string::npos) << closed.warnings[0];
  EXPECT_NEAR(closed.volume, M_PI * 6.0 / 2.0, 0.05);
}

std::string refusal(const embed::TriangleMesh& mesh) {
  try {
    close_surface(mesh, "bad.obj");
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "bad.obj");
    return e.reason();
  }
  return "";
}

TEST(ClosedSurface, SurfacesThatEncloseNoVolumeAreRefused) {
  // a sheet, an open tube (a cylinder without its end caps), a double-sided sheet
  EXPECT_NE(refusal(testing::sheet()).find("open"), std::string::npos);
  embed::TriangleMesh tube = testing::tube_surface([](double t) { return Eigen::Vector3d(0.0, 0.0, 10.0 * t); },
                                                   [](double) { return testing::TubeSection{1.0, 1.0}; }, 20, 24,
                                                   Eigen::Vector3d::UnitX());
  tube.triangles.conservativeResize(tube.num_triangles() - 2 * 24, 3);  // the end fans come last
  EXPECT_NE(refusal(tube).find("open"), std::string::npos) << refusal(tube);
  embed::TriangleMesh sheets = testing::sheet();
  const int n = sheets.num_triangles();
  sheets.triangles.conservativeResize(2 * n, 3);
  for (int t = 0; t < n; ++t) sheets.triangles.row(n + t) << sheets.triangles(t, 0), sheets.triangles(t, 2), sheets.triangles(t, 1);
  EXPECT_FALSE(refusal(sheets).empty());
  embed::TriangleMesh none;
  none.vertices = testing::sheet().vertices;
  none.triangles.resize(0, 3);
  EXPECT_NE(refusal(none).find("no triangles"), std::string::npos);
  embed::TriangleMesh nan = testing::icosphere(1);
  nan.vertices(3, 1) = std::nan("");
  EXPECT_NE(refusal(nan).find("finite"), std::string::npos);
}

}  // namespace
}  // namespace myofem::cage
