// The outer faces of a hex20 mesh: on a box exactly its six sides, facing
// out, covering its surface area; a face two elements share is inside
// whatever the order their nodes list it in.

#include "fem/boundary_faces.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <array>

#include "fem/box_mesh.hpp"

using namespace myofem::fem;

namespace {

Eigen::Vector3d node(const Mesh& mesh, int n) { return mesh.nodes.row(n).transpose(); }

}  // namespace

TEST(BoundaryFaces, BoxSidesFacingOutCoveringTheSurface) {
  const Eigen::Vector3d size(1.0, 2.0, 3.0), origin(-0.5, 0.25, 1.0);
  for (const Eigen::Vector3i& div : {Eigen::Vector3i(1, 1, 1), Eigen::Vector3i(2, 3, 4)}) {
    const Mesh mesh = generate_box(size, div, origin);
    const std::vector<BoundaryFace> faces = boundary_faces(mesh);
    EXPECT_EQ(faces.size(), 2u * (div[0] * div[1] + div[1] * div[2] + div[2] * div[0]));
    const std::vector<int> triangles = boundary_triangles(faces);
    ASSERT_EQ(triangles.size(), 18 * faces.size());

    double area = 0.0;
    for (std::size_t t = 0; t < triangles.size(); t += 3) {
      const Eigen::Vector3d a = node(mesh, triangles[t]), b = node(mesh, triangles[t + 1]), c = node(mesh, triangles[t + 2]);
      const Eigen::Vector3d normal = (b - a).cross(c - a);
      area += 0.5 * normal.norm();
      // the side the triangle lies on, and the way out of the box there
      const Eigen::Vector3d centroid = (a + b + c) / 3.0;
      int sides = 0;
      for (int d = 0; d < 3; ++d) {
        if (std::abs(centroid(d) - origin(d)) < 1e-12) {
          EXPECT_LT(normal(d), 0.0) << "triangle " << t / 3;
          ++sides;
        } else if (std::abs(centroid(d) - origin(d) - size(d)) < 1e-12) {
          EXPECT_GT(normal(d), 0.0) << "triangle " << t / 3;
          ++sides;
        }
      }
      EXPECT_EQ(sides, 1) << "triangle " << t / 3 << " is not on one side of the box";
    }
    EXPECT_NEAR(area, 2.0 * (size[0] * size[1] + size[1] * size[2] + size[2] * size[0]), 1e-12);
  }
}

TEST(BoundaryFaces, SharedFaceIsInsideWhateverItsNodeOrder) {
  Mesh mesh = generate_box({1.0, 1.0, 2.0}, {1, 1, 2});
  // turn the upper brick's local numbering a quarter about its zeta axis: the
  // same brick, its shared face listed from another corner
  const auto& xi = hex20::natural_coords;
  std::array<int, hex20::num_nodes> turned{};
  for (int i = 0; i < hex20::num_nodes; ++i)
    for (int j = 0; j < hex20::num_nodes; ++j)
      if (xi[j][0] == -xi[i][1] && xi[j][1] == xi[i][0] && xi[j][2] == xi[i][2]) turned[i] = j;
  const auto upper = mesh.elements.row(1).eval();
  for (int i = 0; i < hex20::num_nodes; ++i) mesh.elements(1, i) = upper(turned[i]);

  const std::vector<BoundaryFace> faces = boundary_faces(mesh);
  EXPECT_EQ(faces.size(), 10u);
  for (const BoundaryFace& face : faces) {
    bool all_at_middle = true;
    for (int n : face) all_at_middle = all_at_middle && std::abs(mesh.nodes(n, 2) - 1.0) < 1e-12;
    EXPECT_FALSE(all_at_middle) << "the shared face z = 1 counted as outer";
  }
}
