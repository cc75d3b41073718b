// The signed distance to a closed triangle mesh: a cube against the exact
// box distance, a triangulated sphere against the analytic sphere within its
// faceting error, the tree's closest triangle against a scan of all of them,
// the sign inside and outside, and open or inconsistent meshes refused.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>

#include <unistd.h>

#include "contact/mesh_distance.hpp"
#include "contact/sphere_distance.hpp"
#include "distance_checks.hpp"
#include "embed/surface_mesh.hpp"

using namespace myofem;
using myofem::testing::derivative_errors;
using myofem::testing::sample_points;

namespace {

struct Mesh {
  contact::Vertices vertices;
  contact::Triangles triangles;
};

/// The cube [-h, h]^3 as 12 outward triangles.
Mesh cube(double h) {
  Mesh m;
  m.vertices.resize(8, 3);
  for (int i = 0; i < 8; ++i) m.vertices.row(i) << (i & 1 ? h : -h), (i & 2 ? h : -h), (i & 4 ? h : -h);
  m.triangles.resize(12, 3);
  m.triangles << 0, 2, 1, 1, 2, 3,  // z = -h
      4, 5, 6, 5, 7, 6,             // z = +h
      0, 1, 4, 1, 5, 4,             // y = -h
      2, 6, 3, 3, 6, 7,             // y = +h
      0, 4, 2, 2, 4, 6,             // x = -h
      1, 3, 5, 3, 7, 5;             // x = +h
  return m;
}

/// The exact signed distance to the box [-h, h]^3.
double box_distance(const Eigen::Vector3d& x, double h) {
  const Eigen::Vector3d q = x.cwiseAbs() - Eigen::Vector3d::Constant(h);
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/// A UV sphere of radius r: vertices on the sphere, outward triangles.
Mesh uv_sphere(double r, int rings, int segments) {
  Mesh m;
  const int n = 2 + (rings - 1) * segments;
  m.vertices.resize(n, 3);
  m.vertices.row(0) << 0, 0, r;
  m.vertices.row(n - 1) << 0, 0, -r;
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double theta = M_PI * i / rings, phi = 2 * M_PI * j / segments;
      m.vertices.row(1 + (i - 1) * segments + j) << r * std::sin(theta) * std::cos(phi),
          r * std::sin(theta) * std::sin(phi), r * std::cos(theta);
    }
  std::vector<Eigen::Vector3i> faces;
  auto at = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) faces.emplace_back(0, at(1, j), at(1, j + 1));
  for (int i = 1; i < rings - 1; ++i)
    for (int j = 0; j < segments; ++j) {
      faces.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      faces.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  for (int j = 0; j < segments; ++j) faces.emplace_back(n - 1, at(rings - 1, j + 1), at(rings - 1, j));
  m.triangles.resize(static_cast<int>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) m.triangles.row(f) = faces[f].transpose();
  return m;
}

}  // namespace

TEST(MeshDistance, CubeEqualsTheExactBoxDistance) {
  const Mesh m = cube(0.75);
  const contact::MeshDistance field(m.vertices, m.triangles);
  EXPECT_NEAR(field.volume(), 1.5 * 1.5 * 1.5, 1e-12);
  int inside = 0;
  for (const auto& x : sample_points(2000, Eigen::Vector3d::Constant(-2), Eigen::Vector3d::Constant(2))) {
    const double d = field.evaluate(x).distance;
    EXPECT_NEAR(d, box_distance(x, 0.75), 1e-13) << x.transpose();
    inside += d < 0;
  }
  EXPECT_GT(inside, 50);
  // faces, edges and corners from outside: gradient and Hessian match differences
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.2, 0.1, 1.3), Eigen::Vector3d(1.1, 1.2, 0.3),
                                  Eigen::Vector3d(1.0, -1.1, 1.2), Eigen::Vector3d(0.1, 0.2, 0.5)}) {
    const auto e = derivative_errors(field, x);
    EXPECT_LT(e.gradient, 1e-8) << x.transpose();
    EXPECT_LT(e.hessian, 1e-5) << x.transpose();
  }
}

TEST(MeshDistance, TriangulatedSphereIsTheSphereWithinItsFacetingError) {
  const double r = 1.3;
  const Mesh m = uv_sphere(r, 24, 48);
  const contact::MeshDistance field(m.vertices, m.triangles);
  const contact::SphereDistance sphere(Eigen::Vector3d::Zero(), r);
  // the facets lie inside the sphere, each within r - sqrt(r^2 - R^2) of it
  // (R its circumradius): the Hausdorff distance between the two surfaces
  double sagitta = 0;
  for (int t = 0; t < m.triangles.rows(); ++t) {
    const Eigen::Vector3d a = m.vertices.row(m.triangles(t, 0)), b = m.vertices.row(m.triangles(t, 1)),
                          c = m.vertices.row(m.triangles(t, 2));
    const double area2 = (b - a).cross(c - a).norm();
    const double circumradius = (b - a).norm() * (c - b).norm() * (a - c).norm() / (2 * area2);
    sagitta = std::max(sagitta, r - std::sqrt(r * r - circumradius * circumradius));
  }
  double worst = 0;
  for (const auto& x : sample_points(3000, Eigen::Vector3d::Constant(-2.5), Eigen::Vector3d::Constant(2.5), 3)) {
    const double d = field.evaluate(x).distance, exact = sphere.evaluate(x).distance;
    worst = std::max(worst, std::abs(d - exact));
    EXPECT_LE(std::abs(d - exact), sagitta + 1e-12) << x.transpose();
    if (std::abs(exact) > sagitta) {
      EXPECT_EQ(d < 0, exact < 0) << x.transpose();
    }
  }
  std::printf("uv sphere: %d triangles, faceting bound %.4g cm, worst |d_mesh - d_sphere| %.4g cm\n",
              field.num_triangles(), sagitta, worst);
  EXPECT_GT(worst, 0.2 * sagitta);  // the bound is not vacuous
}

TEST(MeshDistance, TreeFindsTheSameClosestDistanceAsAScan) {
  const Mesh m = uv_sphere(1.0, 12, 20);
  const contact::TriangleBvh tree(m.vertices, m.triangles);
  EXPECT_GT(tree.num_nodes(), 10);
  for (const auto& x : sample_points(500, Eigen::Vector3d::Constant(-3), Eigen::Vector3d::Constant(3), 9))
    EXPECT_DOUBLE_EQ(tree.closest(x).squared_distance, tree.closest_brute_force(x).squared_distance);
}

TEST(MeshDistance, InwardOrientedFilesAreTurnedAround) {
  Mesh m = cube(0.5);
  m.triangles.col(1).swap(m.triangles.col(2));
  const contact::MeshDistance field(m.vertices, m.triangles);
  EXPECT_NEAR(field.evaluate(Eigen::Vector3d::Zero()).distance, -0.5, 1e-14);
  EXPECT_NEAR(field.evaluate(Eigen::Vector3d(0, 0, 2)).distance, 1.5, 1e-14);
  EXPECT_TRUE(field.evaluate(Eigen::Vector3d(0, 0, 2)).normal.isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(MeshDistance, RefusesOpenAndInconsistentMeshes) {
  Mesh open = cube(0.5);
  open.triangles.conservativeResize(11, 3);
  EXPECT_NE(contact::closed_surface_problem(open.triangles).find("hole"), std::string::npos);
  EXPECT_THROW(contact::MeshDistance(open.vertices, open.triangles), std::invalid_argument);
  Mesh flipped = cube(0.5);
  flipped.triangles.row(0) = Eigen::Vector3i(0, 1, 2);  // one triangle turned the wrong way
  EXPECT_NE(contact::closed_surface_problem(flipped.triangles), "");
  EXPECT_THROW(contact::MeshDistance(flipped.vertices, flipped.triangles), std::invalid_argument);
  EXPECT_EQ(contact::closed_surface_problem(cube(0.5).triangles), "");
}

TEST(MeshDistance, LoadsAClosedStlThroughAssimp) {
  // an ascii STL has three vertices per facet: assimp's welding closes it
  const Mesh m = cube(0.5);
  // unique per process: other checkouts may run this suite in the same /tmp
  const std::string path = ::testing::TempDir() + "/contact_cube_" + std::to_string(::getpid()) + ".stl";
  {
    std::ofstream out(path);
    out << "solid cube\n";
    for (int t = 0; t < m.triangles.rows(); ++t) {
      out << " facet normal 0 0 0\n  outer loop\n";
      for (int k = 0; k < 3; ++k) {
        const auto v = m.vertices.row(m.triangles(t, k));
        out << "   vertex " << v[0] << ' ' << v[1] << ' ' << v[2] << "\n";
      }
      out << "  endloop\n endfacet\n";
    }
    out << "endsolid cube\n";
  }
  const auto loaded = embed::load_surface(path, 2.0);
  const contact::MeshDistance field(loaded.vertices, loaded.triangles);
  EXPECT_NEAR(field.evaluate(Eigen::Vector3d(0.2, 0.3, 0.1)).distance, box_distance({0.2, 0.3, 0.1}, 1.0), 1e-12);
  EXPECT_NEAR(field.volume(), 8.0, 1e-12);
  std::remove(path.c_str());
}
