// A tendon's own (Kelvin-Voigt) damping: its force and tangents against
// finite differences in both regimes (stretching, and shortening fast,
// where it may not push), the meaning of its damping ratio (the node's
// oscillation on its tendon), that a moving anchor drags nothing along, and
// that paid-out slack lengthens the rope, not the tendon.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fem/dof_map.hpp"
#include "fem/nodal_block_writer.hpp"
#include "muscle/tendon.hpp"
#include "muscle/zajac_curves.hpp"

using namespace myofem;

namespace {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

constexpr double node_mass = 0.044;  // g, the frog's end corner
constexpr double max_force = 6.9e4;  // dyne
constexpr double rest = 0.5;         // cm

/// One node (index 0) on a tendon toward +z from it, anchor moving with `anchor_velocity`.
muscle::TendonSet one_tendon(double damping_ratio, const Eigen::Vector3d& anchor_velocity = Eigen::Vector3d::Zero()) {
  muscle::TendonGroup group;
  group.nodes = {0};
  group.anchors = {Eigen::Vector3d(0.0, 0.0, rest)};
  group.rest_lengths = {rest};
  group.max_forces = {max_force};
  group.damping_ratio = damping_ratio;
  group.node_masses = {node_mass};
  for (int k = 0; k < 3; ++k) {
    muscle::PiecewiseLinear& curve = k == 0 ? group.motion.dx : k == 1 ? group.motion.dy : group.motion.dz;
    curve = muscle::PiecewiseLinear({0.0, 10.0}, {0.0, 10.0 * anchor_velocity[k]});
  }
  return muscle::TendonSet({group});
}

Eigen::Vector3d force_at(const muscle::TendonSet& tendons, const Eigen::Vector3d& x, const Eigen::Vector3d& v,
                         double time = 0.0) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3);
  tendons.add_forces(x, v, time, f);
  return f;
}

void tangents_at(const muscle::TendonSet& tendons, const Eigen::Vector3d& x, const Eigen::Vector3d& v,
                 Eigen::Matrix3d& k, Eigen::Matrix3d& d) {
  const fem::DofMap dofs(1);
  SparseMatrix stiffness(3, 3), damping(3, 3);
  Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(3, 3);
  stiffness = ones.sparseView();
  damping = ones.sparseView();
  stiffness *= 0.0;
  damping *= 0.0;
  fem::NodalBlockWriter ks(dofs, stiffness), ds(dofs, damping);
  tendons.add_tangents(x, v, 0.0, ks, ds);
  k = Eigen::MatrixXd(stiffness);
  d = Eigen::MatrixXd(damping);
}

/// -df/dx and -df/dv by central differences.
void finite_differences(const muscle::TendonSet& tendons, const Eigen::Vector3d& x, const Eigen::Vector3d& v,
                        Eigen::Matrix3d& k, Eigen::Matrix3d& d) {
  const double hx = 1e-7, hv = 1e-5;
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d ex = hx * Eigen::Vector3d::Unit(j), ev = hv * Eigen::Vector3d::Unit(j);
    k.col(j) = -(force_at(tendons, x + ex, v) - force_at(tendons, x - ex, v)) / (2 * hx);
    d.col(j) = -(force_at(tendons, x, v + ev) - force_at(tendons, x, v - ev)) / (2 * hv);
  }
}

}  // namespace

TEST(TendonDamping, TangentsMatchFiniteDifferencesStretchingAndShortening) {
  const muscle::TendonSet tendons = one_tendon(1.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> side(-0.02, 0.02), speed(-3.0, 3.0);
  int stretching = 0, shortening = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // stretched 2-4% (below the node: the tendon runs up to the anchor), moving
    const Eigen::Vector3d x(side(rng), side(rng), -rest * (0.02 + 0.001 * trial / 2.0));
    const Eigen::Vector3d v(speed(rng), speed(rng), 30.0 * speed(rng));
    (v.z() < 0.0 ? stretching : shortening)++;
    Eigen::Matrix3d k, d, fd_k, fd_d;
    tangents_at(tendons, x, v, k, d);
    finite_differences(tendons, x, v, fd_k, fd_d);
    EXPECT_LT((k - fd_k).norm(), 1e-5 * fd_k.norm()) << "trial " << trial << "\n" << k << "\n" << fd_k;
    EXPECT_LT((d - fd_d).norm(), 1e-5 * std::max(fd_d.norm(), 1.0)) << "trial " << trial;
    EXPECT_GE(force_at(tendons, x, v).z(), 0.0) << "a tendon pulls toward its anchor only";
  }
  EXPECT_GT(stretching, 5);
  EXPECT_GT(shortening, 5);
}

TEST(TendonDamping, ItsRatioIsTheNodesOnItsTendon) {
  // about a stretched state at rest: m s^2 + c s + k along the tendon
  for (const double zeta : {0.1, 1.0, 3.0}) {
    const muscle::TendonSet tendons = one_tendon(zeta);
    Eigen::Matrix3d k, d;
    tangents_at(tendons, Eigen::Vector3d(0.0, 0.0, -0.015), Eigen::Vector3d::Zero(), k, d);
    EXPECT_NEAR(d(2, 2) / (2.0 * std::sqrt(k(2, 2) * node_mass)), zeta, 1e-12 * zeta);
    EXPECT_NEAR(d(0, 0), 0.0, 1e-12 * d(2, 2)) << "no damping across the tendon";
  }
}

TEST(TendonDamping, ItDoesNotPushWhenShorteningFastAndIsSmoothWhereItStops) {
  const muscle::TendonSet tendons = one_tendon(1.0);
  const Eigen::Vector3d x(0.0, 0.0, -0.015);
  const double elastic = force_at(tendons, x, Eigen::Vector3d::Zero()).z();
  EXPECT_NEAR(elastic, max_force * muscle::tendon_force_strain(0.03).value, 1e-9 * elastic);
  // the node rushing toward the anchor: the tendon's tension falls toward zero, never below
  for (const double speed : {10.0, 100.0, 1e3, 1e4}) {
    const double t = force_at(tendons, x, Eigen::Vector3d(0.0, 0.0, speed)).z();
    EXPECT_GE(t, 0.0);
    EXPECT_LT(t, elastic);
  }
  EXPECT_LT(force_at(tendons, x, Eigen::Vector3d(0.0, 0.0, 1e4)).z(), 1e-6 * elastic);
  // C1 at dl/dt = 0: the same slope from either side
  const double h = 1e-6;
  const double up = force_at(tendons, x, Eigen::Vector3d(0.0, 0.0, -h)).z() - elastic;
  const double down = elastic - force_at(tendons, x, Eigen::Vector3d(0.0, 0.0, h)).z();
  EXPECT_NEAR(up, down, 1e-6 * std::abs(up));
}

TEST(TendonDamping, AMovingAnchorDragsNothingAlong) {
  // node and anchor moving together: the tendon's length does not change
  const Eigen::Vector3d velocity(3.0, -2.0, 40.0);
  const muscle::TendonSet tendons = one_tendon(1.0, velocity);
  const Eigen::Vector3d x(0.0, 0.0, -0.015);
  const double time = 0.2;
  const Eigen::Vector3d moved = x + time * velocity;
  const Eigen::Vector3d together = force_at(tendons, moved, velocity, time);
  const Eigen::Vector3d at_rest = force_at(one_tendon(1.0), x, Eigen::Vector3d::Zero());
  EXPECT_LT((together - at_rest).norm(), 1e-9 * at_rest.norm());
  // the node at rest while the anchor moves away: the tendon stretches, damped
  EXPECT_GT(force_at(tendons, moved, Eigen::Vector3d::Zero(), time).z(), at_rest.z());
}

TEST(TendonDamping, PaidOutSlackLengthensTheRope) {
  muscle::TendonSet tendons = one_tendon(1.0);
  tendons.groups()[0].payout = {0.1, 0.01, 0.3};
  const Eigen::Vector3d x(0.0, 0.0, -0.015);
  const double before = force_at(tendons, x, Eigen::Vector3d::Zero(), 0.05).z();
  // paid out: 0.3 cm of slack, the node must come 0.3 cm farther to pull as before
  EXPECT_EQ(force_at(tendons, x, Eigen::Vector3d::Zero(), 0.2).z(), 0.0);
  EXPECT_NEAR(force_at(tendons, x - Eigen::Vector3d(0.0, 0.0, 0.3), Eigen::Vector3d::Zero(), 0.2).z(), before,
              1e-9 * before);
  // the payout's rate starts and ends at zero (no jump in the viscous force)
  const auto& payout = tendons.groups()[0].payout;
  EXPECT_EQ(payout.rate(0.1), 0.0);
  EXPECT_EQ(payout.rate(0.11), 0.0);
  EXPECT_NEAR(payout.rate(0.105), 1.5 * 0.3 / 0.01, 1e-9);
  EXPECT_NEAR(payout(0.105), 0.15, 1e-12);
}
