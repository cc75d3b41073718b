// The penalty law's smoothness, and the contact forces' tangents against
// central differences of the forces themselves, for nodes and for embedded
// vertices (x_v = sum N_i x_i) against every kind of collider; the curvature
// term's share of the stiffness is measured by leaving it out.

#include <gtest/gtest.h>

#include <cmath>

#include "contact/capsule_distance.hpp"
#include "contact/contact_set.hpp"
#include "contact/ellipsoid_distance.hpp"
#include "contact/mesh_distance.hpp"
#include "contact/placement.hpp"
#include "contact/plane_distance.hpp"
#include "contact/sphere_distance.hpp"
#include "fem/sparse_assembler.hpp"

using namespace myofem;

TEST(PenaltyLaw, ForceAndSlopeAreContinuousAndTheSlopeIsItsDerivative) {
  const contact::PenaltyLaw law{2e5, 0.04};
  EXPECT_EQ(law(0.04).force, 0.0);
  EXPECT_EQ(law(0.05).force, 0.0);
  const double eps = 1e-9;
  for (double d : {0.04, 0.0}) {  // the two joins: force, slope and curvature continuous (C2)
    EXPECT_NEAR(law(d - eps).force, law(d + eps).force, 1e-3);
    EXPECT_NEAR(law(d - eps).slope, law(d + eps).slope, 1e-2);
    const double h = 1e-6;
    const double below = (law(d - eps).slope - law(d - eps - h).slope) / h;
    const double above = (law(d + eps + h).slope - law(d + eps).slope) / h;
    EXPECT_NEAR(below, above, 1e-3 * 2e5 / 0.04) << d;
  }
  EXPECT_DOUBLE_EQ(law(0.0).force, 2e5 * 0.02);        // k margin / 2 at the surface
  EXPECT_DOUBLE_EQ(law(-0.1).force, 2e5 * (0.1 + 0.02));  // linear beyond
  for (double d = -0.08; d < 0.06; d += 0.0037) {
    const double h = 1e-7;
    EXPECT_NEAR(law(d).slope, (law(d + h).force - law(d - h).force) / (2 * h), 1e-3 * 2e5) << d;
    EXPECT_LE(law(d).slope, 0.0);
  }
  // equilibrium under a load F: penetration F/k - margin/2
  const double load = 1e4;
  EXPECT_NEAR(law(-(load / law.stiffness - law.margin / 2)).force, load, 1e-9);
  const contact::PenaltyLaw sharp{1e3, 0.0};
  EXPECT_EQ(sharp(0.01).force, 0.0);
  EXPECT_DOUBLE_EQ(sharp(-0.01).force, 10.0);
}

namespace {

constexpr int num_nodes = 6;

/// A dense free-DOF matrix pattern for num_nodes nodes.
fem::SparseMatrix dense_pattern() {
  fem::SparseMatrix m(3 * num_nodes, 3 * num_nodes);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < 3 * num_nodes; ++i)
    for (int j = 0; j < 3 * num_nodes; ++j) t.emplace_back(i, j, 0.0);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

/// Forces of `set` at positions x and velocities v (full 3n).
Eigen::VectorXd forces(const contact::ContactSet& set, const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(x.size());
  set.add_forces(x, v, f);
  return f;
}

struct JacobianErrors {
  double stiffness = 0.0;           ///< max |K + df/dx| / max |K|
  double stiffness_no_curvature = 0.0;  ///< the same with K = -p' n n^T only
  double damping = 0.0;             ///< max |D + df/dv| / max |D|
};

/// Checks K = -df/dx and D = -df/dv of a one-collider set by central differences.
JacobianErrors jacobian_errors(contact::Collider collider, const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
  const contact::ContactSet set({collider});
  const fem::DofMap dofs(num_nodes);
  fem::SparseMatrix k = dense_pattern(), d = dense_pattern();
  fem::NodalBlockWriter kw(dofs, k), dw(dofs, d);
  set.add_tangents(x, kw, dw);
  const Eigen::MatrixXd kd = Eigen::MatrixXd(k), dd = Eigen::MatrixXd(d);
  Eigen::MatrixXd fd_k(x.size(), x.size()), fd_d(x.size(), x.size());
  const double h = 1e-7;
  for (int j = 0; j < x.size(); ++j) {
    Eigen::VectorXd xp = x, xm = x, vp = v, vm = v;
    xp[j] += h, xm[j] -= h, vp[j] += h, vm[j] -= h;
    // the position derivative of the damping force is left out by design: take it at v = 0
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(x.size());
    fd_k.col(j) = -(forces(set, xp, zero) - forces(set, xm, zero)) / (2 * h);
    fd_d.col(j) = -(forces(set, x, vp) - forces(set, x, vm)) / (2 * h);
  }
  // the stiffness without the curvature term: zero the collider's Hessian
  JacobianErrors e;
  const double scale = std::max(fd_k.cwiseAbs().maxCoeff(), 1e-300);
  e.stiffness = (kd - fd_k).cwiseAbs().maxCoeff() / scale;
  e.damping = dd.cwiseAbs().maxCoeff() > 0 ? (dd - fd_d).cwiseAbs().maxCoeff() / dd.cwiseAbs().maxCoeff() : 0.0;
  // rebuild K with only the normal term
  Eigen::MatrixXd normal_only = Eigen::MatrixXd::Zero(x.size(), x.size());
  for (int node : collider.nodes) {
    const auto s = collider.distance->evaluate(x.segment<3>(3 * node));
    if (s.distance < collider.law.margin)
      normal_only.block<3, 3>(3 * node, 3 * node) += -collider.law(s.distance).slope * s.normal * s.normal.transpose();
  }
  e.stiffness_no_curvature = collider.surfaces.empty() ? (normal_only - fd_k).cwiseAbs().maxCoeff() / scale : 0.0;
  return e;
}

/// Node positions around `centre`, each within `spread` of it.
Eigen::VectorXd positions_near(const Eigen::Vector3d& centre, double spread, unsigned seed) {
  std::srand(seed);
  Eigen::VectorXd x(3 * num_nodes);
  for (int n = 0; n < num_nodes; ++n) x.segment<3>(3 * n) = centre + spread * Eigen::Vector3d::Random();
  return x;
}

contact::Collider collider_for(std::shared_ptr<const contact::SignedDistance> shape) {
  contact::Collider c;
  c.name = shape->shape();
  c.distance = std::move(shape);
  c.law = {1e5, 0.05};
  c.damping = 30.0;
  for (int n = 0; n < num_nodes; ++n) c.nodes.push_back(n);
  return c;
}

std::shared_ptr<const contact::MeshDistance> icosahedron(double r) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  contact::Vertices v(12, 3);
  v << -1, g, 0, 1, g, 0, -1, -g, 0, 1, -g, 0, 0, -1, g, 0, 1, g, 0, -1, -g, 0, 1, -g, g, 0, -1, g, 0, 1, -g, 0, -1,
      -g, 0, 1;
  v *= r / std::sqrt(1 + g * g);
  contact::Triangles t(20, 3);
  t << 0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3, 9, 4, 3, 4,
      2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1;
  return std::make_shared<contact::MeshDistance>(v, t);
}

}  // namespace

TEST(ContactSet, TangentsAreTheForcesDerivativesForEveryCollider) {
  const Eigen::Matrix3d tilt = contact::axis_angle_rotation(Eigen::Vector3d(1, -1, 2), 25.0);
  struct Case {
    std::shared_ptr<const contact::SignedDistance> shape;
    Eigen::Vector3d near;  // a surface point the nodes are scattered around
  };
  const std::vector<Case> cases = {
      {std::make_shared<contact::PlaneDistance>(Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d(0.2, 0.1, 1)), {0, 0, 0.1}},
      {std::make_shared<contact::SphereDistance>(Eigen::Vector3d(0, 0, -1), 1.0), {0, 0, 0}},
      {std::make_shared<contact::CapsuleDistance>(Eigen::Vector3d(-1, 0, -0.5), Eigen::Vector3d(1, 0.2, -0.5), 0.5),
       {0, 0.05, 0}},
      {std::make_shared<contact::EllipsoidDistance>(Eigen::Vector3d(0, 0, -0.6), Eigen::Vector3d(1.5, 1.0, 0.6), tilt),
       Eigen::Vector3d(0, 0, -0.6) + tilt * Eigen::Vector3d(0, 0, 0.6)},
      {icosahedron(1.0), {0, 0, 0}},  // around the centre of a face or edge of it
  };
  for (const auto& c : cases) {
    Eigen::Vector3d surface_point = c.near;
    if (c.shape->shape() == "mesh") {
      // the centroid of a face, pushed onto it
      const auto s = c.shape->evaluate(Eigen::Vector3d(0.1, 0.2, 2.0));
      surface_point = Eigen::Vector3d(0.1, 0.2, 2.0) - s.distance * s.normal;
    }
    const Eigen::VectorXd x = positions_near(surface_point, 0.04, 17);
    Eigen::VectorXd v = Eigen::VectorXd::Random(x.size());
    const auto e = jacobian_errors(collider_for(c.shape), x, v);
    std::printf("%-9s nodes:    |K - FD| / |K| %.2e (without the curvature term %.2e), |D - FD| / |D| %.2e\n",
                c.shape->shape().c_str(), e.stiffness, e.stiffness_no_curvature, e.damping);
    EXPECT_LT(e.stiffness, 1e-5) << c.shape->shape();
    EXPECT_LT(e.damping, 1e-6) << c.shape->shape();
    if (c.shape->shape() == "sphere" || c.shape->shape() == "capsule" || c.shape->shape() == "ellipsoid") {
      EXPECT_GT(e.stiffness_no_curvature, 10 * e.stiffness) << "curvature matters for " << c.shape->shape();
    }
  }
}

TEST(ContactSet, EmbeddedVerticesSpreadForceAndStiffnessOverTheirHostNodes) {
  // three vertices, each a fixed combination of the nodes (weights sum to 1)
  contact::EmbeddedPoints::Weights weights(3, num_nodes);
  std::vector<Eigen::Triplet<double>> w = {{0, 0, 0.5}, {0, 1, 0.3}, {0, 2, 0.2}, {1, 2, 0.7}, {1, 3, 0.4},
                                           {1, 4, -0.1}, {2, 5, 0.6}, {2, 0, 0.25}, {2, 3, 0.15}};
  weights.setFromTriplets(w.begin(), w.end());
  const auto points =
      std::make_shared<contact::EmbeddedPoints>(contact::EmbeddedPoints::from_interpolation("skin", weights));
  ASSERT_EQ(points->groups.size(), 3u);
  EXPECT_NEAR(points->groups[1].spread, 1.2, 1e-15);
  const auto sphere = std::make_shared<contact::SphereDistance>(Eigen::Vector3d(0, 0, -1), 1.0);
  contact::Collider collider = collider_for(sphere);
  collider.nodes.clear();
  collider.surfaces.push_back(points);
  const Eigen::VectorXd x = positions_near(Eigen::Vector3d(0, 0, 0), 0.05, 23);
  const Eigen::VectorXd v = Eigen::VectorXd::Random(x.size());
  const auto e = jacobian_errors(collider, x, v);
  std::printf("sphere    vertices: |K - FD| / |K| %.2e, |D - FD| / |D| %.2e\n", e.stiffness, e.damping);
  EXPECT_LT(e.stiffness, 1e-5);
  EXPECT_LT(e.damping, 1e-6);

  // the nodal forces of a vertex are N_i f: they sum to the vertex force
  const contact::ContactSet set({collider});
  const Eigen::VectorXd f = forces(set, x, Eigen::VectorXd::Zero(x.size()));
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int n = 0; n < num_nodes; ++n) total += f.segment<3>(3 * n);
  Eigen::Vector3d expected = Eigen::Vector3d::Zero();
  for (int vertex = 0; vertex < 3; ++vertex) {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(points->interpolation, vertex); it; ++it)
      position += it.value() * x.segment<3>(3 * it.col());
    const auto s = sphere->evaluate(position);
    const double sum = Eigen::VectorXd(points->interpolation.row(vertex).transpose()).sum();
    expected += sum * collider.law(s.distance).force * s.normal;
  }
  EXPECT_TRUE(total.isApprox(expected, 1e-12)) << total.transpose() << " vs " << expected.transpose();
  EXPECT_GT(total.norm(), 0.0);
}

TEST(ContactSet, ReportsTheDeepestPenetration) {
  const auto plane = std::make_shared<contact::PlaneDistance>(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  contact::Collider c = collider_for(plane);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3 * num_nodes);
  for (int n = 0; n < num_nodes; ++n) x[3 * n + 2] = 0.1 - 0.03 * n;  // 0.1 .. -0.05
  const auto p = contact::ContactSet({c}).penetrations(x);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0].nodes, 0.05, 1e-15);
  EXPECT_NEAR(p[0].closest_distance, -0.05, 1e-15);
  EXPECT_EQ(p[0].vertices, 0.0);
}

TEST(ContactSet, BroadPhaseSkipsOnlyVerticesThatCannotTouch) {
  // many vertices on spread-out, partly extrapolating (negative) weights over
  // random node triples; the forces must equal a scan of every vertex
  constexpr int nodes = num_nodes;
  std::srand(5);
  std::vector<Eigen::Triplet<double>> w;
  const int vertices = 400;
  for (int v = 0; v < vertices; ++v) {
    const int a = v % nodes, b = (v / nodes) % nodes, c = (v / (nodes * nodes)) % nodes;
    if (a == b || b == c || a == c) continue;
    const double s = Eigen::Vector2d::Random().x() * 0.6, t = Eigen::Vector2d::Random().y() * 0.6;
    w.emplace_back(v, a, 1.0 - s - t);
    w.emplace_back(v, b, s + 0.2);
    w.emplace_back(v, c, t - 0.2);
  }
  contact::EmbeddedPoints::Weights weights(vertices, nodes);
  weights.setFromTriplets(w.begin(), w.end());
  const auto points =
      std::make_shared<contact::EmbeddedPoints>(contact::EmbeddedPoints::from_interpolation("cloud", weights));
  const auto sphere = std::make_shared<contact::SphereDistance>(Eigen::Vector3d(0, 0, -1), 1.0);
  contact::Collider collider = collider_for(sphere);
  collider.nodes.clear();
  collider.surfaces.push_back(points);
  const contact::ContactSet set({collider});
  int touching_runs = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const Eigen::VectorXd x = positions_near(Eigen::Vector3d(0, 0, 0.3), 0.5, seed);
    const Eigen::VectorXd f = forces(set, x, Eigen::VectorXd::Zero(x.size()));
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(x.size());
    for (int v = 0; v < vertices; ++v) {
      Eigen::Vector3d position = Eigen::Vector3d::Zero();
      for (contact::EmbeddedPoints::Weights::InnerIterator it(weights, v); it; ++it)
        position += it.value() * x.segment<3>(3 * it.col());
      const auto s = sphere->evaluate(position);
      const double p = collider.law(s.distance).force;
      for (contact::EmbeddedPoints::Weights::InnerIterator it(weights, v); it; ++it)
        expected.segment<3>(3 * it.col()) += it.value() * p * s.normal;
    }
    EXPECT_LE((f - expected).cwiseAbs().maxCoeff(), 1e-9 * (1 + expected.cwiseAbs().maxCoeff())) << seed;
    touching_runs += expected.norm() > 0;
  }
  EXPECT_GT(touching_runs, 5);
  EXPECT_LT(touching_runs, 40);  // some configurations are out of reach entirely
}
