// Contact between two deforming bodies on their deformed C3D20 boundaries:
// the boundary's signed distance against the exact distance to a box, before
// and after it moves (the tree refitted, not rebuilt); the contact tangents
// against central differences of the forces in both bodies' DOFs (the
// target face's nodes move too), for boundary nodes and embedded vertices,
// with damping; Newton's third law (forces and moments sum to zero to
// round-off); the result independent of the bodies' order; the broad phase
// against a scan of every point; and the pattern it reports.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <limits>
#include <random>

#include "contact/deformed_boundary.hpp"
#include "contact/muscle_contact.hpp"
#include "fem/box_mesh.hpp"
#include "fem/hex20.hpp"
#include "fem/sparse_assembler.hpp"

using namespace myofem;

namespace {

Eigen::VectorXd flat(const fem::Mesh& mesh) {
  return Eigen::Map<const Eigen::VectorXd>(mesh.nodes.data(), mesh.num_dofs());
}

/// The exact signed distance to the box [lower, upper].
double box_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) {
  const Eigen::Vector3d centre = 0.5 * (lower + upper), half = 0.5 * (upper - lower);
  const Eigen::Vector3d q = (x - centre).cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/// Vertices inside elements of `mesh` whose zeta is at least zeta_min: each a
/// row of C3D20 shape function values at random natural coordinates.
std::shared_ptr<const contact::EmbeddedPoints> embedded_cloud(const fem::Mesh& mesh, const std::vector<int>& elements,
                                                             int per_element, double zeta_min, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), top(zeta_min, 1.0);
  std::vector<Eigen::Triplet<double>> weights;
  int row = 0;
  for (int e : elements)
    for (int i = 0; i < per_element; ++i, ++row) {
      fem::hex20::ShapeValues n;
      fem::hex20::shape_functions(Eigen::Vector3d(unit(random), unit(random), top(random)), n);
      for (int k = 0; k < fem::hex20::num_nodes; ++k) weights.emplace_back(row, mesh.elements(e, k), n[k]);
    }
  contact::EmbeddedPoints::Weights matrix(row, mesh.num_nodes());
  matrix.setFromTriplets(weights.begin(), weights.end());
  return std::make_shared<contact::EmbeddedPoints>(contact::EmbeddedPoints::from_interpolation("cloud", matrix));
}

contact::ContactBody body_of(const fem::Mesh& mesh, std::string name, int first_node,
                             std::vector<std::shared_ptr<const contact::EmbeddedPoints>> surfaces = {}) {
  contact::ContactBody body;
  body.name = std::move(name);
  body.first_node = first_node;
  body.rest_positions = flat(mesh);
  body.faces = fem::boundary_faces(mesh);
  body.surfaces = std::move(surfaces);
  return body;
}

/// Two boxes, the upper one sunk `overlap` cm into the top of the lower one,
/// every node then jittered by up to `jitter` cm (so that edges and corners
/// of the deformed boundary bend and their curvature counts).
struct Pair {
  fem::Mesh lower, upper;
  Eigen::VectorXd x;  // combined positions: the lower's nodes, then the upper's
};

Pair overlapping_boxes(double overlap, double jitter, unsigned seed) {
  Pair p;
  p.lower = fem::generate_box({2.0, 1.0, 1.0}, {2, 1, 1}, {0.0, 0.0, 0.0});
  p.upper = fem::generate_box({1.0, 0.6, 0.8}, {1, 1, 2}, {0.37, 0.21, 1.0 - overlap});
  p.x.resize(p.lower.num_dofs() + p.upper.num_dofs());
  p.x << flat(p.lower), flat(p.upper);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < p.x.size(); ++i) p.x[i] += jitter * unit(random);
  return p;
}

fem::SparseMatrix dense_pattern(int n) {
  fem::SparseMatrix m(n, n);
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) t.emplace_back(i, j, 0.0);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

Eigen::VectorXd forces(const contact::MuscleContact& contact, const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(x.size());
  contact.add_forces(x, v, f);
  return f;
}

struct Tangents {
  Eigen::MatrixXd stiffness, damping;
};

Tangents tangents(const contact::MuscleContact& contact, const Eigen::VectorXd& x) {
  const fem::DofMap dofs(static_cast<int>(x.size() / 3));
  fem::SparseMatrix k = dense_pattern(static_cast<int>(x.size())), d = k;
  fem::NodalBlockWriter kw(dofs, k), dw(dofs, d);
  contact.add_tangents(x, kw, dw);
  return {Eigen::MatrixXd(k), Eigen::MatrixXd(d)};
}

}  // namespace

TEST(DeformedBoundary, IsTheSignedDistanceToTheBoxMeshAndFollowsItWhenItMoves) {
  const fem::Mesh mesh = fem::generate_box({2.0, 1.0, 3.0}, {2, 1, 3});
  contact::DeformedBoundary boundary(fem::boundary_faces(mesh), flat(mesh));
  EXPECT_EQ(boundary.num_faces(), 2 * (2 * 1 + 2 * 3 + 1 * 3));
  EXPECT_EQ(boundary.num_triangles(), 6 * boundary.num_faces());
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto check = [&](const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) {
    double worst = 0.0;
    int inside = 0;
    for (int i = 0; i < 400; ++i) {
      const Eigen::Vector3d x = 0.5 * (lower + upper) +
                                (0.5 * (upper - lower) + Eigen::Vector3d::Constant(0.6))
                                    .cwiseProduct(Eigen::Vector3d(unit(random), unit(random), unit(random)));
      const double exact = box_distance(x, lower, upper);
      const auto hit = boundary.closest(x);
      worst = std::max(worst, std::abs(hit.distance - exact));
      EXPECT_NEAR(boundary.distance(x, hit, false).distance, hit.distance, 1e-12);
      inside += exact < 0;
    }
    EXPECT_LT(worst, 1e-12);
    EXPECT_GT(inside, 50);
  };
  check({0, 0, 0}, {2, 1, 3});
  // stretched and moved: the same surface refitted
  const Eigen::Vector3d scale(1.5, 0.7, 1.2), shift(-3.0, 2.0, 0.5);
  Eigen::VectorXd moved = flat(mesh);
  for (int n = 0; n < mesh.num_nodes(); ++n) moved.segment<3>(3 * n) = scale.cwiseProduct(moved.segment<3>(3 * n)) + shift;
  boundary.refit(moved);
  check(shift, shift + scale.cwiseProduct(Eigen::Vector3d(2, 1, 3)));
}

TEST(DeformedBoundary, TurnsAnInwardFacingMeshAndRefusesAnOpenOne) {
  // mirrored nodes turn every element inside out: its faces then face inward
  fem::Mesh mesh = fem::generate_box({1.0, 1.0, 1.0}, {1, 1, 1});
  mesh.nodes.col(0) *= -1.0;
  contact::DeformedBoundary boundary(fem::boundary_faces(mesh), flat(mesh));
  EXPECT_NEAR(boundary.closest({-0.5, 0.5, 0.5}).distance, -0.5, 1e-14);
  EXPECT_NEAR(boundary.closest({-0.5, 0.5, 1.25}).distance, 0.25, 1e-14);
  auto faces = fem::boundary_faces(mesh);
  faces.pop_back();
  EXPECT_THROW(contact::DeformedBoundary(faces, flat(mesh)), std::invalid_argument);
}

TEST(TriangleBvh, ARefittedTreeFindsWhatAScanFinds) {
  const fem::Mesh mesh = fem::generate_box({2.0, 1.0, 3.0}, {4, 2, 6});
  const auto faces = fem::boundary_faces(mesh);
  const std::vector<int> corners = fem::boundary_triangles(faces);
  contact::Triangles triangles(static_cast<int>(corners.size()) / 3, 3);
  for (int t = 0; t < triangles.rows(); ++t) triangles.row(t) << corners[3 * t], corners[3 * t + 1], corners[3 * t + 2];
  contact::Vertices vertices = mesh.nodes;
  contact::TriangleBvh tree(vertices, triangles);
  // bend and twist the bar far from the shape the tree was built on
  for (int n = 0; n < vertices.rows(); ++n) {
    const double z = vertices(n, 2), angle = 0.6 * z;
    const double x = vertices(n, 0) - 1.0, y = vertices(n, 1) - 0.5;
    vertices.row(n) << std::cos(angle) * x - std::sin(angle) * y + 0.3 * z * z, std::sin(angle) * x + std::cos(angle) * y,
        z;
  }
  tree.refit(vertices);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d x(2.5 * unit(random) + 1.0, 2.0 * unit(random), 2.0 * unit(random) + 1.5);
    const auto fast = tree.closest(x), scan = tree.closest_brute_force(x);
    EXPECT_EQ(fast.triangle, scan.triangle);
    EXPECT_EQ(fast.squared_distance, scan.squared_distance);
  }
  EXPECT_THROW(tree.refit(vertices.topRows(3)), std::invalid_argument);
}

namespace {

struct TangentErrors {
  double stiffness = 0.0, damping = 0.0, cross = 0.0, asymmetry = 0.0;
};

/// K = -df/dx and D = -df/dv of `contact` at (x, v) against central
/// differences; cross: the largest block of one body's force against the
/// other's DOFs, relative to K's largest entry.
TangentErrors tangent_errors(const contact::MuscleContact& contact, const Eigen::VectorXd& x, const Eigen::VectorXd& v,
                             int first_upper) {
  const Tangents t = tangents(contact, x);
  const int n = static_cast<int>(x.size());
  Eigen::MatrixXd fd_k(n, n), fd_d(n, n);
  // the force is linear in the velocity: a long step loses nothing to truncation
  const double h = 1e-7, hv = 1e-2;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd xp = x, xm = x, vp = v, vm = v;
    xp[j] += h, xm[j] -= h, vp[j] += hv, vm[j] -= hv;
    fd_k.col(j) = -(forces(contact, xp, zero) - forces(contact, xm, zero)) / (2 * h);
    fd_d.col(j) = -(forces(contact, x, vp) - forces(contact, x, vm)) / (2 * hv);
  }
  const double k_scale = fd_k.cwiseAbs().maxCoeff(), d_scale = fd_d.cwiseAbs().maxCoeff();
  TangentErrors e;
  e.stiffness = (t.stiffness - fd_k).cwiseAbs().maxCoeff() / k_scale;
  e.damping = (t.damping - fd_d).cwiseAbs().maxCoeff() / d_scale;
  const int split = 3 * first_upper;
  e.cross = t.stiffness.topRightCorner(split, n - split).cwiseAbs().maxCoeff() / k_scale;
  e.asymmetry = (t.stiffness - t.stiffness.transpose()).cwiseAbs().maxCoeff() / k_scale;
  return e;
}

}  // namespace

TEST(MuscleContact, TangentsAreTheForcesDerivativesInBothBodiesDofs) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Pair p = overlapping_boxes(0.03, 0.01, seed);
    const auto cloud = embedded_cloud(p.lower, {0, 1}, 25, 0.8, seed);
    const int first_upper = p.lower.num_nodes();
    const contact::MuscleContact contact({body_of(p.lower, "lower", 0, {cloud}), body_of(p.upper, "upper", first_upper)},
                                         {2e4, 0.05}, 40.0);
    const TangentErrors e = tangent_errors(contact, p.x, Eigen::VectorXd::Random(p.x.size()), first_upper);
    std::printf("seed %u: |K - FD| / |K| %.1e, |D - FD| / |D| %.1e, cross blocks %.2f of |K|, asymmetry %.1e\n", seed,
                e.stiffness, e.damping, e.cross, e.asymmetry);
    EXPECT_LT(e.stiffness, 1e-5);
    EXPECT_LT(e.damping, 1e-9);
    EXPECT_GT(e.cross, 0.1);  // the cross blocks (one body's force against the other's DOFs) count
    EXPECT_LT(e.asymmetry, 1e-10);
  }
}

TEST(MuscleContact, TangentsHoldWhereEdgesAndCornersPressIntoFaces) {
  // the upper box tilted 25 degrees about x and 15 about y, its lowest edge
  // and corner pressed into the lower's top face, deep past the margin, and
  // bent: points meet faces, edges and corners on both sides
  Pair p = overlapping_boxes(0.0, 0.0, 1);
  const int first_upper = p.lower.num_nodes();
  const Eigen::Matrix3d tilt = (Eigen::AngleAxisd(0.44, Eigen::Vector3d::UnitX()) *
                                Eigen::AngleAxisd(0.26, Eigen::Vector3d::UnitY())).toRotationMatrix();
  const Eigen::Vector3d pivot(0.87, 0.51, 1.0);
  for (int n = first_upper; n < p.x.size() / 3; ++n) {
    Eigen::Vector3d y = tilt * (p.x.segment<3>(3 * n) - pivot);
    y.z() += 0.02 * y.x() * y.x();  // a slight bend
    p.x.segment<3>(3 * n) = pivot + y + Eigen::Vector3d(0.0, 0.0, -0.12);
  }
  const auto cloud = embedded_cloud(p.upper, {0}, 60, -1.0, 4);
  const contact::MuscleContact contact({body_of(p.lower, "lower", 0), body_of(p.upper, "upper", first_upper, {cloud})},
                                       {3e4, 0.03}, 25.0);
  EXPECT_GT(contact.deepest_penetration(p.x), 0.05);
  const TangentErrors e = tangent_errors(contact, p.x, Eigen::VectorXd::Random(p.x.size()), first_upper);
  std::printf("tilted: |K - FD| / |K| %.1e, |D - FD| / |D| %.1e, cross blocks %.2f of |K|, asymmetry %.1e\n",
              e.stiffness, e.damping, e.cross, e.asymmetry);
  EXPECT_LT(e.stiffness, 1e-5);
  EXPECT_LT(e.damping, 1e-9);
  EXPECT_GT(e.cross, 0.1);
  EXPECT_LT(e.asymmetry, 1e-10);
}

TEST(MuscleContact, ForcesAreEqualAndOppositeAndHaveNoMoment) {
  for (unsigned seed : {4u, 5u, 6u, 7u}) {
    const Pair p = overlapping_boxes(0.1, 0.02, seed);
    const auto cloud = embedded_cloud(p.lower, {0, 1}, 40, 0.7, seed);
    const int first_upper = p.lower.num_nodes();
    for (double damping : {0.0, 55.0}) {
      const contact::MuscleContact contact(
          {body_of(p.lower, "lower", 0, {cloud}), body_of(p.upper, "upper", first_upper)}, {1e5, 0.02}, damping);
      const Eigen::VectorXd v = Eigen::VectorXd::Random(p.x.size());
      const Eigen::VectorXd f = forces(contact, p.x, v);
      Eigen::Vector3d total = Eigen::Vector3d::Zero(), on_upper = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
      double magnitude = 0.0;
      for (int node = 0; node < f.size() / 3; ++node) {
        total += f.segment<3>(3 * node);
        if (node >= first_upper) on_upper += f.segment<3>(3 * node);
        moment += p.x.segment<3>(3 * node).cross(f.segment<3>(3 * node));
        magnitude += f.segment<3>(3 * node).norm();
      }
      std::printf("seed %u damping %4.0f: |sum f| / sum |f| %.1e, |sum x x f| / sum |f| %.1e, push up %.3g dyne\n", seed,
                  damping, total.norm() / magnitude, moment.norm() / magnitude, on_upper.z());
      EXPECT_GT(on_upper.z(), 0.0);  // the upper body is pushed up, the lower down
      EXPECT_LT(total.norm(), 1e-13 * magnitude);
      // damping acts along the normal too, at the same two points: no moment either
      EXPECT_LT(moment.norm(), 1e-12 * magnitude);
    }
  }
}

TEST(MuscleContact, TheBodiesOrderDoesNotMatter) {
  const Pair p = overlapping_boxes(0.08, 0.02, 9);
  const auto cloud = embedded_cloud(p.lower, {0, 1}, 30, 0.7, 9);
  const int num_lower = p.lower.num_nodes(), num_upper = p.upper.num_nodes();
  const contact::MuscleContact forward({body_of(p.lower, "lower", 0, {cloud}), body_of(p.upper, "upper", num_lower)},
                                       {1e5, 0.02}, 10.0);
  const contact::MuscleContact backward({body_of(p.upper, "upper", 0), body_of(p.lower, "lower", num_upper, {cloud})},
                                        {1e5, 0.02}, 10.0);
  const Eigen::VectorXd v = Eigen::VectorXd::Random(p.x.size());
  // the same state in the other numbering: the upper's nodes first
  auto swap = [&](const Eigen::VectorXd& y) {
    Eigen::VectorXd out(y.size());
    out << y.tail(3 * num_upper), y.head(3 * num_lower);
    return out;
  };
  const Eigen::VectorXd f = forces(forward, p.x, v), g = swap(forces(backward, swap(p.x), swap(v)));
  EXPECT_LT((f - g).cwiseAbs().maxCoeff(), 1e-12 * f.cwiseAbs().maxCoeff());
  EXPECT_GT(f.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(forward.deepest_penetration(p.x), backward.deepest_penetration(swap(p.x)));
}

TEST(MuscleContact, ReportsTheDeepestPenetrationAndNothingWhenApart) {
  const Pair touching = overlapping_boxes(0.13, 0.0, 1);
  const contact::MuscleContact contact(
      {body_of(touching.lower, "lower", 0), body_of(touching.upper, "upper", touching.lower.num_nodes())}, {1e5, 0.02});
  EXPECT_NEAR(contact.deepest_penetration(touching.x), 0.13, 1e-12);
  const Pair apart = overlapping_boxes(-0.021, 0.0, 1);  // a gap just wider than the margin
  EXPECT_EQ(contact.deepest_penetration(apart.x), 0.0);
  EXPECT_EQ(forces(contact, apart.x, Eigen::VectorXd::Zero(apart.x.size())).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(contact.closest_approach(apart.x, 0.02), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(contact.closest_approach(apart.x, 1.0), 0.021, 1e-12);
  const Pair close = overlapping_boxes(-0.019, 0.0, 1);  // inside the margin: a push, no penetration
  EXPECT_EQ(contact.deepest_penetration(close.x), 0.0);
  EXPECT_NEAR(contact.closest_approach(close.x, 1.0), 0.019, 1e-12);
  EXPECT_NEAR(contact.closest_approach(touching.x, 1.0), -0.13, 1e-12);
  EXPECT_GT(forces(contact, close.x, Eigen::VectorXd::Zero(close.x.size())).cwiseAbs().maxCoeff(), 0.0);
}

TEST(MuscleContact, BroadPhaseSkipsOnlyPointsThatCannotTouch) {
  int touching = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    // the upper box placed anywhere over the lower one, near or not
    Pair p = overlapping_boxes(0.0, 0.0, seed);
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const Eigen::Vector3d offset(0.6 * unit(random), 0.6 * unit(random), 0.15 * unit(random));
    for (int n = p.lower.num_nodes(); n < p.x.size() / 3; ++n) p.x.segment<3>(3 * n) += offset;
    const auto cloud = embedded_cloud(p.lower, {0, 1}, 30, 0.5, seed);
    const int first_upper = p.lower.num_nodes();
    // the closest triangle alone (blend 0), as the scan below takes it
    const contact::PenaltyLaw law{1e5, 0.05};
    const contact::MuscleContact contact(
        {body_of(p.lower, "lower", 0, {cloud}), body_of(p.upper, "upper", first_upper)}, law, 0.0, 0.0);
    const Eigen::VectorXd f = forces(contact, p.x, Eigen::VectorXd::Zero(p.x.size()));
    // a scan: every vertex of the cloud against the upper's surface (the
    // nodes' share is the same with or without the cloud)
    const contact::MuscleContact nodes_only(
        {body_of(p.lower, "lower", 0), body_of(p.upper, "upper", first_upper)}, law, 0.0, 0.0);
    Eigen::VectorXd expected = forces(nodes_only, p.x, Eigen::VectorXd::Zero(p.x.size()));
    contact::DeformedBoundary upper(fem::boundary_faces(p.upper), flat(p.upper));
    upper.refit(p.x.tail(p.upper.num_dofs()));
    for (int vertex = 0; vertex < cloud->interpolation.rows(); ++vertex) {
      Eigen::Vector3d position = Eigen::Vector3d::Zero();
      for (contact::EmbeddedPoints::Weights::InnerIterator it(cloud->interpolation, vertex); it; ++it)
        position += it.value() * p.x.segment<3>(3 * it.col());
      const auto hit = upper.closest(position);
      const auto s = upper.distance(position, hit, false);
      const double push = law(s.distance).force;
      if (push == 0.0) continue;
      for (contact::EmbeddedPoints::Weights::InnerIterator it(cloud->interpolation, vertex); it; ++it)
        expected.segment<3>(3 * it.col()) += it.value() * push * s.normal;
      for (int j = 0; j < 3; ++j) expected.segment<3>(3 * (first_upper + hit.nodes[j])) += push * s.gradient.segment<3>(3 + 3 * j);
    }
    EXPECT_LE((f - expected).cwiseAbs().maxCoeff(), 1e-9 * (1 + expected.cwiseAbs().maxCoeff())) << seed;
    touching += expected.cwiseAbs().maxCoeff() > 0;
  }
  EXPECT_GT(touching, 2);
  EXPECT_LT(touching, 12);
}

// Between evaluations each point keeps a lower bound on its distance from the
// other body (separation_bounds.hpp) and is not searched while that bound is
// out of reach: the forces at a configuration must be those a fresh contact
// computes there, whatever configurations came before, when the bodies
// approach in small steps (bounds in use), jump (re-based), deform and go back.
TEST(MuscleContact, TheForcesAtAConfigurationDoNotDependOnTheOnesBefore) {
  Pair p = overlapping_boxes(0.0, 0.0, 3);
  const auto lower_cloud = embedded_cloud(p.lower, {0, 1}, 40, 0.3, 5);
  const auto upper_cloud = embedded_cloud(p.upper, {0, 1}, 40, -1.0, 6);
  const int first_upper = p.lower.num_nodes();
  const contact::PenaltyLaw law{1e5, 0.05};
  auto make = [&] {
    return contact::MuscleContact({body_of(p.lower, "lower", 0, {lower_cloud}), body_of(p.upper, "upper", first_upper, {upper_cloud})},
                                  law, 10.0);
  };
  const contact::MuscleContact kept = make();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::VectorXd rest = p.x;
  int touching = 0;
  double height = 0.25;  // the upper box's lift, cm
  for (int step = 0; step < 240; ++step) {
    // down in small steps, a jump back up now and then, wobbling sideways
    height += step % 37 == 36 ? 0.1 : -0.004;
    Eigen::VectorXd x = rest;
    for (int n = first_upper; n < x.size() / 3; ++n)
      x.segment<3>(3 * n) += Eigen::Vector3d(0.2 * std::sin(0.05 * step), 0.1 * std::cos(0.07 * step), height);
    for (int i = 0; i < x.size(); ++i) x[i] += 2e-3 * unit(random);  // both bodies deform a little
    const Eigen::VectorXd v = Eigen::VectorXd::Constant(x.size(), 0.3);
    const Eigen::VectorXd f = forces(kept, x, v);
    const contact::MuscleContact fresh = make();
    ASSERT_EQ(f, forces(fresh, x, v)) << "step " << step;
    ASSERT_EQ(kept.deepest_penetration(x), fresh.deepest_penetration(x)) << "step " << step;
    touching += f.cwiseAbs().maxCoeff() > 0.0;
  }
  EXPECT_GT(touching, 20);
  EXPECT_LT(touching, 200);
}

TEST(MuscleContact, TheReportedPairsHoldEveryCrossBlockOfTheTangents) {
  const Pair p = overlapping_boxes(0.05, 0.02, 13);
  const auto cloud = embedded_cloud(p.lower, {0, 1}, 30, 0.7, 13);
  const int first_upper = p.lower.num_nodes();
  const contact::MuscleContact contact({body_of(p.lower, "lower", 0, {cloud}), body_of(p.upper, "upper", first_upper)},
                                       {1e5, 0.03}, 20.0);
  const auto pairs = contact.coupled_node_pairs(p.x);
  const Tangents t = tangents(contact, p.x);
  int blocks = 0;
  for (int a = 0; a < first_upper; ++a)
    for (int b = first_upper; b < p.x.size() / 3; ++b) {
      const bool nonzero = t.stiffness.block<3, 3>(3 * a, 3 * b).cwiseAbs().maxCoeff() > 0 ||
                           t.damping.block<3, 3>(3 * a, 3 * b).cwiseAbs().maxCoeff() > 0;
      const bool listed = std::binary_search(pairs.begin(), pairs.end(), std::make_pair(a, b));
      if (nonzero) {
        EXPECT_TRUE(listed) << a << " " << b;
      }
      blocks += nonzero;
    }
  EXPECT_GT(blocks, 10);
  // a slack lists more pairs, never fewer
  const auto wider = contact.coupled_node_pairs(p.x, 0.2);
  EXPECT_TRUE(std::includes(wider.begin(), wider.end(), pairs.begin(), pairs.end()));
  EXPECT_GT(wider.size(), pairs.size());
}

TEST(MuscleContact, DampingSeesOnlyTheNormalRateOfApproach) {
  // frictionless: a rigid motion of both bodies together (translation and
  // rotation), or the upper one sliding along the interface, costs nothing
  const Pair p = overlapping_boxes(0.015, 0.0, 1);  // flat faces: the normals are the face normals
  const int first_upper = p.lower.num_nodes();
  const contact::MuscleContact contact({body_of(p.lower, "lower", 0), body_of(p.upper, "upper", first_upper)},
                                       {1e5, 0.02}, 80.0);
  const Eigen::VectorXd still = forces(contact, p.x, Eigen::VectorXd::Zero(p.x.size()));
  const double scale = still.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  const Eigen::Vector3d translation(0.3, -1.2, 0.7), spin(0.4, -0.2, 0.9);
  Eigen::VectorXd rigid(p.x.size()), sliding = Eigen::VectorXd::Zero(p.x.size()), pressing = sliding;
  for (int n = 0; n < p.x.size() / 3; ++n) {
    rigid.segment<3>(3 * n) = translation + spin.cross(p.x.segment<3>(3 * n));
    if (n >= first_upper) {
      sliding.segment<3>(3 * n) = Eigen::Vector3d(0.8, -0.5, 0.0);
      pressing.segment<3>(3 * n) = Eigen::Vector3d(0.0, 0.0, -0.5);
    }
  }
  EXPECT_LT((forces(contact, p.x, rigid) - still).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_LT((forces(contact, p.x, sliding) - still).cwiseAbs().maxCoeff(), 1e-12 * scale);
  // pressing on: the damping pushes the upper body back up, harder
  Eigen::Vector3d push_still = Eigen::Vector3d::Zero(), push_pressing = Eigen::Vector3d::Zero();
  const Eigen::VectorXd f = forces(contact, p.x, pressing);
  for (int n = first_upper; n < p.x.size() / 3; ++n) {
    push_still += still.segment<3>(3 * n);
    push_pressing += f.segment<3>(3 * n);
  }
  EXPECT_GT(push_pressing.z(), push_still.z() + 1.0);
}

TEST(MuscleContact, ADeepPointIsPushedOutTheNearestWayWithTheLinearLaw) {
  // a small brick wholly inside the lower box, 0.15 to 0.25 cm under its top
  // face (the nearest), no node of the box in or near it: each of its nodes
  // is pushed straight up with k (depth + margin / 2), the linear law
  const fem::Mesh lower = fem::generate_box({2.0, 1.0, 1.0}, {2, 1, 1});
  const fem::Mesh small = fem::generate_box({0.2, 0.2, 0.1}, {1, 1, 1}, {0.9, 0.4, 0.75});
  const contact::PenaltyLaw law{1e5, 0.02};
  const int first_small = lower.num_nodes();
  const contact::MuscleContact contact({body_of(lower, "lower", 0), body_of(small, "small", first_small)}, law);
  Eigen::VectorXd x(lower.num_dofs() + small.num_dofs());
  x << flat(lower), flat(small);
  const Eigen::VectorXd f = forces(contact, x, Eigen::VectorXd::Zero(x.size()));
  for (int node = 0; node < small.num_nodes(); ++node) {
    const double depth = 1.0 - small.nodes(node, 2);
    const Eigen::Vector3d expected(0.0, 0.0, law(-depth).force);
    EXPECT_LT((f.segment<3>(3 * (first_small + node)) - expected).norm(), 1e-9 * expected.z()) << node;
  }
  EXPECT_NEAR(contact.deepest_penetration(x), 0.25, 1e-12);
}
