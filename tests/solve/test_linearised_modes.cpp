// Modes of the linearised whole model against analytic limits:
// - a stiff block held only by pre-stretched tendons moves as a rigid body on
//   springs: its axial mode is sqrt(k_axial / m) with k_axial the tendons'
//   summed F0_t f_T'(strain) / l_slack, its lateral mode sqrt(sum(T / l) / m)
//   (the strings' geometric stiffness), within the block's own compliance;
// - with mass-proportional damping D = alpha M every mode has
//   zeta = alpha / (2 omega) exactly, conjugate pairs and overdamped real pairs.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fem/box_mesh.hpp"
#include "model/muscle_system.hpp"
#include "muscle/zajac_curves.hpp"
#include "solve/linearised_modes.hpp"
#include "solve/newton_equilibrium.hpp"

using namespace myofem;

namespace {

constexpr double youngs_modulus = 1e11;  // dyne/cm^2: the block is rigid next to its tendons
constexpr double density = 1.04;
constexpr double tendon_force = 1e5;     // F0_t per tendon, dyne
constexpr double slack_length = 1.0;     // cm
constexpr double strain = 0.05;          // beyond the toe region: f_T is linear there

struct TendonBlock {
  std::unique_ptr<fem::ElasticBody> body;
  std::unique_ptr<model::ElasticOperators> operators;
  std::unique_ptr<model::MuscleSystem> system;
  int num_tendons = 0;
};

/// A 1 cm cube, free, with a tendon from each corner of its bottom face
/// pulling -z and from each of its top face pulling +z, all at `strain`.
TendonBlock tendon_block(double mass_damping) {
  TendonBlock b;
  const fem::Mesh mesh = fem::generate_box({1.0, 1.0, 1.0}, {1, 1, 1}, {-0.5, -0.5, 0.0});
  b.body = std::make_unique<fem::ElasticBody>(mesh, fem::MaterialConstants{youngs_modulus, 0.3, density},
                                              std::vector<int>{});
  b.operators = std::make_unique<model::ElasticOperators>(model::make_elastic_operators(
      *b.body, Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(mesh.num_dofs()), mass_damping, 0.0));
  std::vector<muscle::TendonGroup> groups;
  for (auto [set, dz] : {std::pair{"ZMIN_CORNERS", -1.0}, std::pair{"ZMAX_CORNERS", 1.0}}) {
    muscle::TendonGroup g;
    g.name = set;
    for (int n : mesh.node_sets.at(set)) {
      g.nodes.push_back(n);
      g.anchors.push_back(mesh.nodes.row(n).transpose() + Eigen::Vector3d(0.0, 0.0, (1.0 + strain) * slack_length * dz));
      g.rest_lengths.push_back(slack_length);
      g.max_forces.push_back(tendon_force);
      ++b.num_tendons;
    }
    groups.push_back(g);
  }
  b.system = std::make_unique<model::MuscleSystem>(*b.body, *b.operators, std::nullopt, muscle::TendonSet(groups),
                                                   muscle::Activation(muscle::PiecewiseLinear::constant(0.0)));
  return b;
}

/// Share of mode k's mass in rigid translation along each of `axes`, summed.
double translation_share(const solve::LinearisedModes& modes, const Eigen::MatrixXd& mass, int k,
                         std::initializer_list<int> axes) {
  double share = 0.0;
  for (int axis : axes) {
    Eigen::VectorXd translation = Eigen::VectorXd::Zero(mass.rows());
    for (Eigen::Index i = axis; i < mass.rows(); i += 3) translation[i] = 1.0;
    share += std::pow(modes.shapes.col(k).dot(mass * translation), 2) / translation.dot(mass * translation);
  }
  return share;
}

/// The modes ordered by their share in translation along `axes`, largest first.
std::vector<int> by_translation(const solve::LinearisedModes& modes, const Eigen::MatrixXd& mass,
                                std::initializer_list<int> axes) {
  std::vector<int> order(static_cast<std::size_t>(modes.shapes.cols()));
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return translation_share(modes, mass, a, axes) > translation_share(modes, mass, b, axes);
  });
  return order;
}

}  // namespace

TEST(LinearisedModes, StiffBlockOnTendonsIsARigidBodyOnSprings) {
  const TendonBlock b = tendon_block(0.0);
  const int n = b.system->size();
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(n);
  solve::NewtonOptions newton;
  newton.force_scale = tendon_force;
  const Eigen::VectorXd u = solve::solve_equilibrium(*b.system, 0.0, rest, newton).displacement;
  const solve::LinearisedModes modes = solve::linearised_modes(*b.system, 0.0, u, rest, 12, false);
  EXPECT_LT(modes.stiffness_asymmetry, 1e-12);
  // held only by tendons, and no zero (rigid) modes: the tendons hold all six motions
  EXPECT_GT(modes.undamped_omega2[0], 0.0);

  const double mass = density * 1.0;  // g
  const double tension = tendon_force * muscle::tendon_force_strain(strain).value;
  const double k_axial = b.num_tendons * tendon_force * muscle::tendon_force_strain(strain).slope / slack_length;
  const double k_lateral = b.num_tendons * tension / ((1.0 + strain) * slack_length);
  // the block's compliance in series with the tendons: k_axial / (E A / L) bounds the relative shift of omega^2
  const double tolerance = k_axial / (youngs_modulus * 1.0 / 1.0);
  ASSERT_LT(tolerance, 1e-3);

  const Eigen::MatrixXd m = Eigen::MatrixXd(b.system->mass());
  const int axial = by_translation(modes, m, {2}).front();
  std::printf("axial: %.9g rad/s, analytic %.9g; lateral: %.9g rad/s, analytic %.9g; tolerance %.3g\n",
              std::sqrt(modes.undamped_omega2[axial]), std::sqrt(k_axial / mass),
              std::sqrt(modes.undamped_omega2[by_translation(modes, m, {0, 1}).front()]), std::sqrt(k_lateral / mass),
              tolerance);
  EXPECT_GT(translation_share(modes, m, axial, {2}), 0.99) << "the axial mode is a rigid translation";
  EXPECT_NEAR(std::sqrt(modes.undamped_omega2[axial]), std::sqrt(k_axial / mass), tolerance * std::sqrt(k_axial / mass));
  // x and y are alike (a square section): two lateral modes of one frequency, any mix of x and y
  const std::vector<int> lateral = by_translation(modes, m, {0, 1});
  for (int k : {lateral[0], lateral[1]}) {
    EXPECT_GT(translation_share(modes, m, k, {0, 1}), 0.99) << k;
    EXPECT_NEAR(std::sqrt(modes.undamped_omega2[k]), std::sqrt(k_lateral / mass), tolerance * std::sqrt(k_lateral / mass))
        << k;
  }
}

TEST(LinearisedModes, MassProportionalDampingGivesAlphaOverTwoOmega) {
  // the axial mode (~5.4e3 rad/s) is underdamped, the lateral ones (~1.1e3) overdamped
  const double alpha = 4000.0;  // 1/s
  const TendonBlock b = tendon_block(alpha);
  const int n = b.system->size();
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(n);
  solve::NewtonOptions newton;
  newton.force_scale = tendon_force;
  const Eigen::VectorXd u = solve::solve_equilibrium(*b.system, 0.0, rest, newton).displacement;
  const int count = 12;
  const solve::LinearisedModes modes = solve::linearised_modes(*b.system, 0.0, u, rest, count, true);
  ASSERT_EQ(modes.damped.size(), static_cast<std::size_t>(count));
  int overdamped = 0, underdamped = 0;
  for (int i = 0; i < count; ++i) {
    const double omega = std::sqrt(modes.undamped_omega2[i]);
    const double zeta = alpha / (2.0 * omega);
    const solve::DampedMode& d = modes.damped[static_cast<std::size_t>(i)];
    EXPECT_NEAR(d.damping_ratio, zeta, 1e-7 * zeta) << "mode " << i + 1;
    EXPECT_NEAR(d.natural_omega, omega, 1e-7 * omega) << "mode " << i + 1;
    EXPECT_NEAR(d.damped_omega, zeta < 1.0 ? omega * std::sqrt(1.0 - zeta * zeta) : 0.0, 1e-6 * omega) << "mode " << i + 1;
    (zeta < 1.0 ? underdamped : overdamped) += 1;
  }
  EXPECT_GT(overdamped, 0);
  EXPECT_GT(underdamped, 0);
}
