// The muscle with a jointed rigid body (coupling = "dynamic"): the coupled
// tangents against finite differences, and the rigid part through CVODE
// against analytic solutions, with the muscle's tendon replaced by a known
// constant force at the insertion: the static equilibrium angle where the
// force's moment balances gravity's, and a small free swing's period
// against the physical pendulum's 2 pi sqrt(I / (m g d)).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include "model/dynamics.hpp"
#include "model/model.hpp"
#include "scene/scene.hpp"

using namespace myofem;

namespace {

std::string write_scene(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/jointed_" + name + "_" + std::to_string(::getpid()) + ".toml";
  std::ofstream(path) << text;
  return path;
}

// a short muscle hanging along y with its end tied to a forearm below the hinge
const char* coupled_scene = R"(
[mesh]
generator = "box"
size = [1.0, 4.0, 1.0]
divisions = [1, 2, 1]
origin = [0.5, 1.0, -0.5]
[material]
model = "neo_hookean"
youngs_modulus = 1e5
poisson_ratio = 0.45
density = 1.04
[gravity]
acceleration = [0.0, -980.0, 0.0]
[damping]
mass = 1.0
stiffness = 1e-3
[muscle]
max_isometric_force = 2e6
fiber_direction = "eta"
force_velocity = FV
activation = [[0.0, 0.6]]
[[tendon]]
nset = "YMAX"
direction = [0.0, 1.0, 0.0]
rest_length = 1.0
[joint]
coupling = "dynamic"
hinge = [0.0, 0.0, 0.0]
axis = [0.1, 0.0, 1.0]
insertion = [1.2, -2.0, 0.1]
nset = "YMIN"
limits_deg = [0.0, 20.0]
limit_stiffness = 1e9
mass = 500.0
hand = [0.5, -20.0, 0.0]
hand_mass = 200.0
damping = 1e4
tendon_rest_length = 2.0
applied_force = [1e4, 0.0, 0.0]
)";

std::string with(std::string text, const std::string& key, const std::string& value) {
  text.replace(text.find(key), key.size(), value);
  return text;
}

Eigen::MatrixXd dense(const solve::SparseMatrix& m) { return Eigen::MatrixXd(m); }

}  // namespace

class CoupledTangents : public ::testing::TestWithParam<std::tuple<bool, double>> {};

// K = -df/dq and D = -df/dq_dot, coupling row and column included, at a
// stretched, moving state (inside the limits and beyond the upper one).
TEST_P(CoupledTangents, MatchFiniteDifferences) {
  const auto [force_velocity, angle_deg] = GetParam();
  const auto path = write_scene("tangents", with(coupled_scene, "FV", force_velocity ? "true" : "false"));
  const scene::Scene scene = scene::load_scene(path);
  const model::Model model = model::build_model(scene, 1.0);
  const model::Dynamics dynamics(model);
  ASSERT_NE(dynamics.jointed(), nullptr);
  const auto& system = *dynamics.jointed();
  const int n = system.size();
  ASSERT_EQ(n, system.num_muscle_dofs() + 1);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> small(-0.05, 0.05);
  Eigen::VectorXd u(n), v(n);
  for (int i = 0; i < n; ++i) {
    u[i] = small(rng);
    v[i] = 20.0 * small(rng);
  }
  u[n - 1] = angle_deg * M_PI / 180.0;  // initial angle 0: q = theta
  v[n - 1] = 0.7;

  solve::SparseMatrix stiffness = system.mass(), damping = system.mass();
  // K at zero velocity (the stiffness-damping force's change with position is left out by design)
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  system.tangents(0.1, u, zero, stiffness, damping);
  Eigen::MatrixXd fd_k(n, n);
  Eigen::VectorXd plus(n), minus(n);
  const double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd up = u, um = u;
    up[j] += h;
    um[j] -= h;
    system.force(0.1, up, zero, plus);
    system.force(0.1, um, zero, minus);
    fd_k.col(j) = -(plus - minus) / (2 * h);
  }
  const Eigen::MatrixXd k = dense(stiffness);
  EXPECT_LT((k - fd_k).norm(), 1e-6 * fd_k.norm()) << "stiffness";
  EXPECT_LT((k.row(n - 1) - fd_k.row(n - 1)).norm(), 1e-6 * fd_k.norm()) << "joint row";
  EXPECT_GT(k.row(n - 1).head(n - 1).norm(), 1e-3 * fd_k.norm()) << "the coupling is there";

  // D at the moving state
  system.tangents(0.1, u, v, stiffness, damping);
  Eigen::MatrixXd fd_d(n, n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd vp = v, vm = v;
    vp[j] += h;
    vm[j] -= h;
    system.force(0.1, u, vp, plus);
    system.force(0.1, u, vm, minus);
    fd_d.col(j) = -(plus - minus) / (2 * h);
  }
  EXPECT_LT((dense(damping) - fd_d).norm(), 1e-6 * fd_d.norm()) << "damping";
  // a damped tendon's K is not symmetric once it moves (its dl/dt turns with it)
  EXPECT_FALSE(system.symmetric_tangents());
  if (!force_velocity) {
    EXPECT_LT((k - k.transpose()).norm(), 1e-12 * k.norm());
  }
}

INSTANTIATE_TEST_SUITE_P(InsideAndBeyondTheLimit, CoupledTangents,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(15.0, 25.0)));

namespace {

// a forearm on its own (tendon_max_force = 0): hinge at the origin, axis z,
// hanging along -y at 0; a stiff, heavily damped block stands for the idle
// muscle (it settles at once and leaves CVODE's steps to the swing)
std::string pendulum_scene(double applied_force, double damping, double initial_deg, double duration) {
  char text[2048];
  std::snprintf(text, sizeof text, R"(
[mesh]
generator = "box"
size = [1.0, 1.0, 1.0]
divisions = [1, 1, 1]
origin = [2.0, 0.0, 0.0]
[material]
model = "corotational"
youngs_modulus = 1e7
poisson_ratio = 0.3
density = 1.0
[gravity]
acceleration = [0.0, -980.0, 0.0]
[damping]
mass = 3000.0
[[fixed]]
nset = "YMIN"
[joint]
coupling = "dynamic"
hinge = [0.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
insertion = [0.0, -4.0, 0.0]
nset = "YMAX"
limits_deg = [-90.0, 170.0]
initial_angle_deg = %.17g
mass = 1000.0
center_of_mass = [0.0, -15.0, 0.0]
hand = [0.0, -30.0, 0.0]
hand_mass = 250.0
damping = %.17g
tendon_max_force = 0.0
applied_force = [%.17g, 0.0, 0.0]
[simulation]
duration = %.17g
output_interval = 0.001
rtol = 1e-8
atol = 1e-10
)", initial_deg, damping, applied_force, duration);
  return text;
}

// gravity moment W sin(theta) with W = g (m d + m_h L), inertia I = m L^2 / 3 + m_h L^2
constexpr double g = 980.0, m = 1000.0, d = 15.0, m_hand = 250.0, L = 30.0, r = 4.0;
constexpr double weight_moment = g * (m * d + m_hand * L);
constexpr double inertia = m * L * L / 3.0 + m_hand * L * L;

std::vector<std::pair<double, double>> run(const std::string& scene_text, const std::string& name) {
  const scene::Scene scene = scene::load_scene(write_scene(name, scene_text));
  const model::Model model = model::build_model(scene, scene.simulation.duration);
  const model::Dynamics dynamics(model);
  EXPECT_NEAR(model.joint->body.inertia, inertia, 1e-9 * inertia);
  std::vector<std::pair<double, double>> angles;
  dynamics.integrate(scene.simulation.integrator, scene.simulation.duration,
                     scene.simulation.output_interval, [&](double t, const Eigen::VectorXd& state, const Eigen::VectorXd&) {
                       angles.emplace_back(t, dynamics.joint_angle(state));
                     });
  return angles;
}

}  // namespace

// A horizontal force F at the insertion (r below the hinge) has the moment
// F r cos(theta); gravity's is -W sin(theta): tan(theta*) = F r / W.
TEST(JointedMuscleSystem, SettlesAtTheTorqueBalanceAngle) {
  const double target = 40.0 * M_PI / 180.0;
  const double force = std::tan(target) * weight_moment / r;
  // near-critical damping of the linearised swing about theta*
  const double stiffness = std::hypot(weight_moment, force * r);
  const double damping = 2.0 * std::sqrt(stiffness * inertia);
  const auto angles = run(pendulum_scene(force, damping, 0.0, 3.0), "balance");
  const double final_angle = angles.back().second;
  std::printf("torque balance: theta* = %.9f deg, simulated %.9f deg (error %.2e rad)\n", target * 180 / M_PI,
              final_angle * 180 / M_PI, final_angle - target);
  EXPECT_NEAR(final_angle, target, 1e-7);
}

// Small free swings: T = 2 pi sqrt(I / W) (1 + theta0^2 / 16 + 11 theta0^4 / 3072).
TEST(JointedMuscleSystem, SmallSwingHasThePendulumPeriod) {
  const double amplitude = 3.0 * M_PI / 180.0;
  const double period = 2.0 * M_PI * std::sqrt(inertia / weight_moment) *
                        (1.0 + amplitude * amplitude / 16.0 + 11.0 * std::pow(amplitude, 4) / 3072.0);
  const auto angles = run(pendulum_scene(0.0, 0.0, 3.0, 3.2 * period), "swing");
  // downward zero crossings, linearly interpolated between outputs
  std::vector<double> crossings;
  for (std::size_t i = 1; i < angles.size(); ++i) {
    const auto [t0, a0] = angles[i - 1];
    const auto [t1, a1] = angles[i];
    if (a0 > 0.0 && a1 <= 0.0) crossings.push_back(t0 + (t1 - t0) * a0 / (a0 - a1));
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  double peak = 0.0;  // over the last swing
  for (const auto& [t, a] : angles)
    if (t > crossings.back() - period) peak = std::max(peak, std::abs(a));
  std::printf("swing: period %.9f s, pendulum %.9f s (relative error %.2e); amplitude kept to %.2e rad\n", measured,
              period, measured / period - 1.0, peak - amplitude);
  EXPECT_NEAR(measured / period, 1.0, 2e-5);
  EXPECT_NEAR(peak, amplitude, 1e-6);  // undamped: the amplitude stays
}
