// Free-form deformation of a surface by a curved 20-node mesh: the rest
// embedding reproduces every vertex; an affine motion of the nodes moves every
// vertex affinely, extrapolated ones just outside the mesh included; vertices
// far outside give an error with their count and the worst distance; vertex
// normals point outward; and embedding 10k vertices takes well under a second.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "embed/point_location.hpp"
#include "embed/surface_embedding.hpp"
#include "embed/vertex_normals.hpp"
#include "fem/box_mesh.hpp"
#include "fem/element_geometry.hpp"
#include "fem/quadrature.hpp"
#include "util/errors.hpp"

namespace embed = myofem::embed;
namespace fem = myofem::fem;
namespace hex20 = myofem::fem::hex20;

namespace {

const char* const face_set_names[] = {"XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"};

// a 1 x 1 x 6 box with its interior nodes jiggled, then bent around the y axis
// and twisted about z: curved, distorted, still valid elements
fem::Mesh curved_mesh(const Eigen::Vector3i& divisions) {
  fem::Mesh mesh = fem::generate_box({1.0, 1.0, 6.0}, divisions, {-0.5, -0.5, 0.0});
  std::set<int> boundary;
  for (const char* name : face_set_names)
    boundary.insert(mesh.node_sets.at(name).begin(), mesh.node_sets.at(name).end());

  std::mt19937 rng(11);
  const Eigen::Array3d spacing = Eigen::Array3d(1.0, 1.0, 6.0) / divisions.cast<double>().array();
  std::uniform_real_distribution<double> jiggle(-0.1, 0.1);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    if (boundary.count(n)) continue;
    for (int k = 0; k < 3; ++k) mesh.nodes(n, k) += jiggle(rng) * spacing[k];
  }

  const double radius = 5.0;  // bend radius, cm
  const double twist = 0.15;  // rad per cm
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double x = mesh.nodes(n, 0);
    const double y = mesh.nodes(n, 1);
    const double z = mesh.nodes(n, 2);
    const double angle = twist * z;
    const double xt = std::cos(angle) * x - std::sin(angle) * y;
    const double yt = std::sin(angle) * x + std::cos(angle) * y;
    const double bend = z / radius;
    mesh.nodes(n, 0) = radius - (radius - xt) * std::cos(bend);
    mesh.nodes(n, 1) = yt;
    mesh.nodes(n, 2) = (radius - xt) * std::sin(bend);
  }
  return mesh;
}

// (element, face) pairs on the mesh boundary: all 8 face nodes on one box face
std::vector<std::pair<int, int>> boundary_faces(const fem::Mesh& mesh) {
  std::vector<std::pair<int, int>> out;
  for (int e = 0; e < mesh.num_elements(); ++e)
    for (int f = 0; f < hex20::num_faces; ++f)
      for (const char* name : face_set_names) {
        const auto& set = mesh.node_sets.at(name);
        bool all = true;
        for (const int a : hex20::faces[f])
          all = all && std::binary_search(set.begin(), set.end(), mesh.elements(e, a));
        if (all) {
          out.emplace_back(e, f);
          break;
        }
      }
  return out;
}

// the natural direction normal to face f and its side: (k, +1 or -1)
std::pair<int, int> face_axis(int face) {
  const auto& first = hex20::natural_coords[hex20::faces[face][0]];
  for (int k = 0; k < 3; ++k) {
    bool constant = true;
    for (const int a : hex20::faces[face]) constant = constant && hex20::natural_coords[a][k] == first[k];
    if (constant) return {k, first[k]};
  }
  return {-1, 0};
}

struct Samples {
  embed::TriangleMesh surface;
  int num_outside = 0;
};

// points at random natural coordinates of random elements, points on nodes and
// faces, and (when `outside_reach` > 0) points extrapolated just past boundary faces
Samples sample_points(const fem::Mesh& mesh, int num_inside, int num_outside, double outside_reach,
                      unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> element(0, mesh.num_elements() - 1);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < num_inside; ++i) {
    const int e = element(rng);
    Eigen::Vector3d xi(unit(rng), unit(rng), unit(rng));
    if (i % 5 == 0) xi[i % 3] = (i % 2 == 0) ? 1.0 : -1.0;  // on a face
    points.push_back(embed::map_to_element(mesh.element_coords(e), xi));
  }
  for (int n = 0; n < mesh.num_nodes(); n += 7) points.push_back(mesh.nodes.row(n).transpose());

  Samples out;
  const auto faces = boundary_faces(mesh);
  std::uniform_int_distribution<int> face(0, static_cast<int>(faces.size()) - 1);
  std::uniform_real_distribution<double> reach(0.1 * outside_reach, outside_reach);
  for (int i = 0; i < num_outside && !faces.empty(); ++i) {
    const auto [e, f] = faces[face(rng)];
    const auto [axis, side] = face_axis(f);
    Eigen::Vector3d xi(unit(rng), unit(rng), unit(rng));
    xi[axis] = side * (1.0 + reach(rng));
    points.push_back(embed::map_to_element(mesh.element_coords(e), xi));
    ++out.num_outside;
  }
  out.surface.vertices.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t v = 0; v < points.size(); ++v)
    out.surface.vertices.row(static_cast<Eigen::Index>(v)) = points[v].transpose();
  out.surface.name = "samples";
  return out;
}

}  // namespace

TEST(SurfaceEmbedding, CurvedMeshIsValid) {
  const fem::Mesh mesh = curved_mesh({2, 2, 6});
  const auto rule = fem::gauss_hex(3);
  for (int e = 0; e < mesh.num_elements(); ++e)
    EXPECT_FALSE(fem::find_invalid_jacobian(mesh.element_coords(e), rule).has_value()) << e;
  EXPECT_FALSE(boundary_faces(mesh).empty());
}

TEST(SurfaceEmbedding, RestEmbeddingReproducesVertices) {
  const fem::Mesh mesh = curved_mesh({2, 2, 6});
  const Samples samples = sample_points(mesh, 600, 200, 0.04, 3);
  const auto embedding = embed::SurfaceEmbedding::embed(mesh, samples.surface, 0.05, "samples");
  ASSERT_EQ(embedding.num_vertices(), samples.surface.num_vertices());
  EXPECT_EQ(embedding.num_nodes(), mesh.num_nodes());
  EXPECT_GT(embedding.num_outside(), samples.num_outside / 2);

  const auto rest = embedding.deform(mesh.nodes);
  EXPECT_LT((rest - samples.surface.vertices).rowwise().norm().maxCoeff(), 1e-9);

  // inside vertices have natural coordinates in the cube; all rows sum to one
  for (int v = 0; v < embedding.num_vertices(); ++v) {
    if (embedding.outside_distances()[v] == 0.0) {
      EXPECT_LE(embedding.natural_coords().row(v).cwiseAbs().maxCoeff(), 1.0 + 1e-9);
    }
    EXPECT_NEAR(embedding.interpolation().row(v).sum(), 1.0, 1e-12);
    EXPECT_EQ(embedding.interpolation().row(v).nonZeros(), hex20::num_nodes);
  }
}

TEST(SurfaceEmbedding, AffineMotionMovesVerticesAffinely) {
  const fem::Mesh mesh = curved_mesh({2, 2, 6});
  const Samples samples = sample_points(mesh, 400, 200, 0.04, 5);
  const auto embedding = embed::SurfaceEmbedding::embed(mesh, samples.surface, 0.05, "samples");

  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::Matrix3d linear;
    for (int i = 0; i < 9; ++i) linear.data()[i] = unit(rng);
    const Eigen::RowVector3d translation(unit(rng), unit(rng), unit(rng));
    const embed::SurfaceEmbedding::Positions moved_nodes =
        (mesh.nodes * linear.transpose()).rowwise() + translation;
    const embed::SurfaceEmbedding::Positions expected =
        (samples.surface.vertices * linear.transpose()).rowwise() + translation;
    const auto moved = embedding.deform(moved_nodes);
    EXPECT_LT((moved - expected).rowwise().norm().maxCoeff(), 1e-9) << trial;
  }

  // the extrapolated vertices really are outside, some with |xi| > 1
  int num_extrapolated = 0;
  for (int v = 0; v < embedding.num_vertices(); ++v)
    if (embedding.natural_coords().row(v).cwiseAbs().maxCoeff() > 1.0 + 1e-9) ++num_extrapolated;
  EXPECT_GT(num_extrapolated, 0);
  EXPECT_EQ(num_extrapolated, embedding.num_outside());
  EXPECT_GT(embedding.outside_distances().maxCoeff(), 0.0);
  EXPECT_LE(embedding.outside_distances().maxCoeff(), 0.05);
}

TEST(SurfaceEmbedding, VerticesFarOutsideAreAnError) {
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 1.0}, {2, 2, 2});
  embed::TriangleMesh surface;
  surface.vertices.resize(20, 3);
  // 5 inside, 3 within tolerance, 12 beyond x = 1 by 0.06 .. 0.31
  for (int v = 0; v < 5; ++v) surface.vertices.row(v) << 0.1 + 0.2 * v, 0.5, 0.3;
  for (int v = 5; v < 8; ++v) surface.vertices.row(v) << 1.02, 0.2 * (v - 4), 0.5;
  for (int v = 8; v < 20; ++v) surface.vertices.row(v) << 1.06 + 0.25 * (v - 8) / 11.0, 0.5, 0.25;
  try {
    embed::SurfaceEmbedding::embed(mesh, surface, 0.05, "frog.obj");
    FAIL() << "expected InputError";
  } catch (const myofem::InputError& error) {
    const std::string expected =
        "surface 'frog.obj': 12 vertices lie outside the mesh by more than 0.05 cm (worst 0.31 cm)";
    EXPECT_EQ(std::string(error.what()).substr(0, expected.size()), expected) << error.what();
    EXPECT_NE(std::string(error.what()).find("(1.310, 0.500, 0.250)"), std::string::npos)
        << error.what();
  }

  // one vertex: singular wording; and with a loose tolerance it embeds
  surface.vertices.conservativeResize(9, 3);
  try {
    embed::SurfaceEmbedding::embed(mesh, surface, 0.05, "frog.obj");
    FAIL() << "expected InputError";
  } catch (const myofem::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("1 vertex lies outside"), std::string::npos)
        << error.what();
  }
  const auto embedding = embed::SurfaceEmbedding::embed(mesh, surface, 0.1, "frog.obj");
  EXPECT_EQ(embedding.num_outside(), 4);
  EXPECT_NEAR(embedding.outside_distances().maxCoeff(), 0.06, 1e-12);
  EXPECT_LT((embedding.deform(mesh.nodes) - surface.vertices).norm(), 1e-12);
}

TEST(SurfaceEmbedding, RejectsBadArguments) {
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 1.0}, {1, 1, 1});
  embed::TriangleMesh surface;
  surface.vertices.resize(1, 3);
  surface.vertices << 0.5, 0.5, 0.5;
  EXPECT_THROW(embed::SurfaceEmbedding::embed(mesh, surface, -1.0, "s"), std::invalid_argument);
  const auto embedding = embed::SurfaceEmbedding::embed(mesh, surface, 0.0, "s");
  EXPECT_THROW(embedding.deform(mesh.nodes.topRows(3)), std::invalid_argument);
  EXPECT_THROW(embed::SurfaceEmbedding::embed(fem::Mesh{}, surface, 0.1, "s"), myofem::InputError);
}

// Timing lives in tools/bench_frame.cpp; this prints it and checks the result only,
// so a loaded machine cannot fail it.
TEST(SurfaceEmbedding, EmbedsTenThousandVerticesExactly) {
  const fem::Mesh mesh = curved_mesh({4, 4, 16});
  ASSERT_EQ(mesh.num_elements(), 256);
  const Samples samples = sample_points(mesh, 9000, 1000, 0.04, 23);
  ASSERT_GE(samples.surface.num_vertices(), 10000);
  const auto start = std::chrono::steady_clock::now();
  const auto embedding = embed::SurfaceEmbedding::embed(mesh, samples.surface, 0.05, "samples");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("embed_seconds", std::to_string(seconds));
  std::printf("embedded %d vertices in %d elements in %.3f s\n", embedding.num_vertices(),
              mesh.num_elements(), seconds);
  EXPECT_LT((embedding.deform(mesh.nodes) - samples.surface.vertices).rowwise().norm().maxCoeff(), 1e-9);
}

// ---- vertex normals ----

namespace {

embed::TriangleMesh unit_cube() {
  embed::TriangleMesh mesh;
  mesh.vertices.resize(8, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  mesh.triangles.resize(12, 3);
  for (int q = 0; q < 6; ++q) {
    mesh.triangles.row(2 * q) << quads[q][0], quads[q][1], quads[q][2];
    mesh.triangles.row(2 * q + 1) << quads[q][0], quads[q][2], quads[q][3];
  }
  return mesh;
}

// latitude-longitude sphere of radius `radius` about `centre`, outward triangles
embed::TriangleMesh uv_sphere(int num_around, int num_along, double radius,
                              const Eigen::Vector3d& centre) {
  const double pi = std::acos(-1.0);
  embed::TriangleMesh mesh;
  const int num_rings = num_along - 1;
  mesh.vertices.resize(num_around * num_rings + 2, 3);
  for (int r = 0; r < num_rings; ++r) {
    const double polar = pi * (r + 1) / num_along;
    for (int a = 0; a < num_around; ++a) {
      const double azimuth = 2.0 * pi * a / num_around;
      mesh.vertices.row(r * num_around + a) =
          (centre + radius * Eigen::Vector3d(std::sin(polar) * std::cos(azimuth),
                                             std::sin(polar) * std::sin(azimuth), std::cos(polar)))
              .transpose();
    }
  }
  const int north = num_around * num_rings;
  const int south = north + 1;
  mesh.vertices.row(north) = (centre + Eigen::Vector3d(0, 0, radius)).transpose();
  mesh.vertices.row(south) = (centre - Eigen::Vector3d(0, 0, radius)).transpose();
  std::vector<Eigen::Vector3i> triangles;
  for (int a = 0; a < num_around; ++a) {
    const int b = (a + 1) % num_around;
    triangles.emplace_back(north, a, b);
    for (int r = 0; r + 1 < num_rings; ++r) {
      const int top = r * num_around;
      const int bottom = (r + 1) * num_around;
      triangles.emplace_back(top + a, bottom + a, bottom + b);
      triangles.emplace_back(top + a, bottom + b, top + b);
    }
    triangles.emplace_back(south, (num_rings - 1) * num_around + b, (num_rings - 1) * num_around + a);
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    mesh.triangles.row(static_cast<Eigen::Index>(t)) = triangles[t].transpose();
  return mesh;
}

}  // namespace

TEST(VertexNormals, CubeNormalsPointOutward) {
  const auto cube = unit_cube();
  const auto normals = embed::vertex_normals(cube.vertices, cube.triangles);
  ASSERT_EQ(normals.rows(), 8);
  const Eigen::RowVector3d centre(0.5, 0.5, 0.5);
  for (int v = 0; v < 8; ++v) {
    EXPECT_NEAR(normals.row(v).norm(), 1.0, 1e-14);
    // outward: within the octant of the corner
    const Eigen::RowVector3d outward = cube.vertices.row(v) - centre;
    EXPECT_GT(normals.row(v).dot(outward.normalized()), 0.8) << v;
    for (int k = 0; k < 3; ++k) EXPECT_GT(normals(v, k) * outward[k], 0.0) << v;
  }
}

TEST(VertexNormals, SphereNormalsAreRadial) {
  const Eigen::Vector3d centre(0.3, -0.2, 2.0);
  const auto sphere = uv_sphere(32, 16, 0.7, centre);
  const auto normals = embed::vertex_normals(sphere.vertices, sphere.triangles);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const Eigen::RowVector3d radial = (sphere.vertices.row(v) - centre.transpose()).normalized();
    EXPECT_NEAR(normals.row(v).norm(), 1.0, 1e-14);
    EXPECT_GT(normals.row(v).dot(radial), 0.995) << v;
  }
}

TEST(VertexNormals, ScaleAndRotationInvariant) {
  const auto sphere = uv_sphere(12, 8, 1.0, Eigen::Vector3d::Zero());
  const auto normals = embed::vertex_normals(sphere.vertices, sphere.triangles);
  for (const double scale : {1e-8, 1e8}) {
    const embed::SurfaceVertices scaled = scale * sphere.vertices;
    EXPECT_LT((embed::vertex_normals(scaled, sphere.triangles) - normals).norm(), 1e-12) << scale;
  }
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const embed::SurfaceVertices rotated = sphere.vertices * rotation.transpose();
  EXPECT_LT((embed::vertex_normals(rotated, sphere.triangles) - normals * rotation.transpose()).norm(),
            1e-12);
}

TEST(VertexNormals, IsolatedVertexGetsZero) {
  auto cube = unit_cube();
  cube.vertices.conservativeResize(9, 3);
  cube.vertices.row(8) << 5, 5, 5;
  const auto normals = embed::vertex_normals(cube.vertices, cube.triangles);
  EXPECT_EQ(normals.row(8).norm(), 0.0);
}

TEST(VertexNormals, DeformedSurfaceNormalsFollowTheMesh) {
  // a sphere inside a box mesh, stretched with the mesh: normals stay outward
  const fem::Mesh mesh = fem::generate_box({2.0, 2.0, 2.0}, {2, 2, 2}, {-1.0, -1.0, -1.0});
  const auto sphere = uv_sphere(24, 12, 0.8, Eigen::Vector3d::Zero());
  const auto embedding = embed::SurfaceEmbedding::embed(mesh, sphere, 0.0, "sphere");
  const Eigen::Matrix3d stretch = Eigen::Vector3d(2.0, 0.5, 1.0).asDiagonal();
  const embed::SurfaceEmbedding::Positions nodes = mesh.nodes * stretch;
  const auto moved = embedding.deform(nodes);
  const auto normals = embed::vertex_normals(moved, sphere.triangles);
  // an ellipsoid's outward normal is along its gradient, x / a^2
  const Eigen::Array3d semi_axes(1.6, 0.4, 0.8);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const Eigen::RowVector3d gradient =
        (moved.row(v).array() / (semi_axes * semi_axes).transpose()).matrix().normalized();
    EXPECT_GT(normals.row(v).dot(gradient), 0.98) << v;
  }
}

// ---- the frog assets made by tools/make_frog_assets.py ----

TEST(FrogAssets, GastrocnemiusEmbedsInTheSceneBox) {
  const std::string path = std::string(MYOFEM_SOURCE_DIR) + "/assets/frog_gastrocnemius.obj";
  const embed::TriangleMesh surface = embed::load_surface(path);
  // 528 quads and 48 cap triangles: the paper's 576 polygons
  EXPECT_EQ(surface.num_triangles(), 2 * 528 + 48);
  EXPECT_EQ(surface.num_vertices(), 554);

  // the scene's mesh: the paper's 1 x 1 x 4 bricks in a 1 x 1 x 6 cm box;
  // every vertex is inside, so a zero tolerance is enough
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 6.0}, {1, 1, 4}, {-0.5, -0.5, 0.0});
  const auto embedding = embed::SurfaceEmbedding::embed(mesh, surface, 0.0, surface.name);
  EXPECT_EQ(embedding.num_outside(), 0);
  EXPECT_LT((embedding.deform(mesh.nodes) - surface.vertices).norm(), 1e-12);

  // outward normals: away from the muscle's axis on the belly
  const auto normals = embed::vertex_normals(surface.vertices, surface.triangles);
  for (int v = 0; v < surface.num_vertices(); ++v) {
    const double z = surface.vertices(v, 2);
    if (z < 1.0 || z > 5.0) continue;
    const Eigen::RowVector2d radial = surface.vertices.row(v).head<2>();
    EXPECT_GT(normals.row(v).head<2>().dot(radial), 0.0) << v;
  }
}

TEST(FrogAssets, PropsLoadAndStayClearOfTheMuscle) {
  for (const char* name : {"frog_bone.obj", "frog_clamp.obj"}) {
    const embed::TriangleMesh prop =
        embed::load_surface(std::string(MYOFEM_SOURCE_DIR) + "/assets/" + name);
    EXPECT_GT(prop.num_triangles(), 200) << name;
    const double low = prop.vertices.col(2).minCoeff();
    const double high = prop.vertices.col(2).maxCoeff();
    EXPECT_TRUE(high < 0.0 || low > 6.5) << name << ": z in " << low << " .. " << high;
  }
}
