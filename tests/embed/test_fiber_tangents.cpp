// The fibers' direction at embedded vertices (embed/fiber_tangents.hpp):
// under an affine deformation x = A X of a box mesh whose fibers run along
// zeta (= z), every vertex's tangent is A e_z (up to length); vertices in an
// element without fibers get none.

#include <gtest/gtest.h>

#include "embed/fiber_tangents.hpp"
#include "fem/box_mesh.hpp"

using namespace myofem;

TEST(FiberTangents, AnAffineDeformationTurnsThemAsItTurnsTheFibers) {
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 2.0}, {1, 1, 2}, Eigen::Vector3d::Zero());
  embed::TriangleMesh surface;
  surface.vertices.resize(3, 3);
  surface.vertices << 0.3, 0.4, 0.5, 0.7, 0.2, 0.9, 0.5, 0.5, 1.6;  // two in the lower element, one in the upper
  surface.triangles.resize(1, 3);
  surface.triangles << 0, 1, 2;
  const auto embedding = embed::SurfaceEmbedding::embed(mesh, surface, 0.01, "points");
  std::vector<int> directions(mesh.num_elements(), 2);
  const int upper = embedding.elements()[2];
  directions[upper] = -1;
  const embed::FiberTangents tangents(embedding, mesh, directions);

  Eigen::Matrix3d a;
  a << 1.2, 0.3, -0.4, 0.1, 0.9, 0.5, -0.2, 0.4, 1.4;
  const embed::SurfaceEmbedding::Positions moved = mesh.nodes * a.transpose();
  const embed::SurfaceEmbedding::Positions t = tangents.tangents(moved);
  const Eigen::Vector3d expected = (a * Eigen::Vector3d::UnitZ()).normalized();
  for (int v = 0; v < 2; ++v) EXPECT_TRUE(t.row(v).normalized().transpose().isApprox(expected, 1e-9)) << t.row(v);
  EXPECT_EQ(t.row(2).norm(), 0.0) << "no fibers in the upper element";
}
