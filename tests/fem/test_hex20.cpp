// Properties of the 20-node serendipity shape functions: interpolation at the
// nodes, partition of unity (inside and outside the element), exact
// reproduction of complete quadratics, and derivatives against finite differences.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "fem/hex20.hpp"

namespace hex20 = myofem::fem::hex20;

namespace {

Eigen::Vector3d node_xi(int i) {
  const auto& c = hex20::natural_coords[i];
  return Eigen::Vector3d(c[0], c[1], c[2]);
}

std::vector<Eigen::Vector3d> sample_points(double range) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-range, range);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 50; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  return points;
}

}  // namespace

TEST(Hex20, KroneckerDeltaAtNodes) {
  hex20::ShapeValues n;
  for (int i = 0; i < hex20::num_nodes; ++i) {
    hex20::shape_functions(node_xi(i), n);
    for (int j = 0; j < hex20::num_nodes; ++j) EXPECT_NEAR(n[j], i == j ? 1.0 : 0.0, 1e-15);
  }
}

TEST(Hex20, PartitionOfUnityInsideAndOutside) {
  hex20::ShapeValues n;
  hex20::ShapeGradients g;
  for (const auto& xi : sample_points(1.5)) {
    hex20::shape_functions(xi, n);
    hex20::shape_gradients(xi, g);
    EXPECT_NEAR(n.sum(), 1.0, 1e-13);
    EXPECT_NEAR(g.colwise().sum().norm(), 0.0, 1e-13);
  }
}

TEST(Hex20, ReproducesCompleteQuadratics) {
  // serendipity elements span the complete quadratic polynomials
  auto f = [](const Eigen::Vector3d& x) {
    return 0.3 + 1.1 * x[0] - 0.7 * x[1] + 0.2 * x[2] + 0.5 * x[0] * x[0] - 0.4 * x[1] * x[1] +
           0.9 * x[2] * x[2] + 0.6 * x[0] * x[1] - 0.8 * x[1] * x[2] + 0.25 * x[0] * x[2];
  };
  hex20::ShapeValues n;
  for (const auto& xi : sample_points(1.0)) {
    hex20::shape_functions(xi, n);
    double interpolated = 0.0;
    for (int i = 0; i < hex20::num_nodes; ++i) interpolated += n[i] * f(node_xi(i));
    EXPECT_NEAR(interpolated, f(xi), 1e-13);
  }
}

TEST(Hex20, GradientsMatchFiniteDifferences) {
  const double h = 1e-6;
  hex20::ShapeValues plus, minus;
  hex20::ShapeGradients g;
  for (const auto& xi : sample_points(1.2)) {
    hex20::shape_gradients(xi, g);
    for (int d = 0; d < 3; ++d) {
      Eigen::Vector3d step = Eigen::Vector3d::Zero();
      step[d] = h;
      hex20::shape_functions(xi + step, plus);
      hex20::shape_functions(xi - step, minus);
      const hex20::ShapeValues fd = (plus - minus) / (2 * h);
      EXPECT_LT((fd - g.col(d)).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
}

TEST(Hex20, EdgeAndFaceTablesAreConsistent) {
  // each edge's mid node sits halfway between its corners, in natural coordinates
  for (const auto& edge : hex20::edges)
    EXPECT_TRUE(((node_xi(edge.first) + node_xi(edge.second)) / 2 - node_xi(edge.mid)).isZero());
  // edges_along[d] differ only in direction d
  for (int d = 0; d < 3; ++d)
    for (int e : hex20::edges_along[d]) {
      const Eigen::Vector3d delta = node_xi(hex20::edges[e].second) - node_xi(hex20::edges[e].first);
      EXPECT_DOUBLE_EQ(delta[d], 2.0);
      EXPECT_DOUBLE_EQ(delta.norm(), 2.0);
    }
  // every face: its 8 nodes share one natural coordinate, and corners wind outward
  for (const auto& face : hex20::faces) {
    const Eigen::Vector3d c0 = node_xi(face[0]);
    const Eigen::Vector3d normal = (node_xi(face[1]) - c0).cross(node_xi(face[3]) - c0);
    for (int i = 0; i < hex20::num_face_nodes; ++i) EXPECT_GT(node_xi(face[i]).dot(normal), 0.0);
  }
}
