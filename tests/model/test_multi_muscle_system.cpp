// Several muscles as one system (solve/multi_muscle_system.hpp): its
// tangents, with the contact between the muscles and a joint that both
// drive, against central differences of its force; a CVODE run in which one
// muscle falls onto another, the pattern growing as contact begins, with
// the contact forces summing to zero at every output.

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "contact/muscle_contact.hpp"
#include "fem/box_mesh.hpp"
#include "fem/elastic_body.hpp"
#include "model/multi_muscle_system.hpp"
#include "muscle/fiber_bundle.hpp"
#include "solve/cvode_integrator.hpp"

using namespace myofem;

namespace {

/// One muscle: a neo-Hookean box held at one face, fibers along `fiber_axis`.
struct Muscle {
  std::unique_ptr<fem::ElasticBody> body;
  std::unique_ptr<model::ElasticOperators> operators;
  std::optional<muscle::FiberBundle> fibers;
  double activation = 0.0;

  Muscle(const Eigen::Vector3d& size, const Eigen::Vector3i& divisions, const Eigen::Vector3d& origin,
         const std::vector<std::string>& held, int fiber_axis, double activation_level, double youngs_modulus = 2e4) {
    fem::Mesh mesh = fem::generate_box(size, divisions, origin);
    std::vector<int> fixed;
    for (const std::string& set : held)
      for (int node : mesh.node_sets.at(set))
        for (int d = 0; d < 3; ++d) fixed.push_back(3 * node + d);
    body = std::make_unique<fem::ElasticBody>(std::move(mesh), fem::MaterialConstants{youngs_modulus, 0.45, 1.04}, fixed);
    operators = std::make_unique<model::ElasticOperators>(model::make_elastic_operators(
        *body, Eigen::Vector3d(0.0, 0.0, -980.0), Eigen::VectorXd::Zero(body->dofs().num_full()), 10.0, 1e-3, false,
        fem::NonlinearModel::neo_hookean));
    std::vector<int> elements(body->mesh().num_elements());
    for (int e = 0; e < body->mesh().num_elements(); ++e) elements[e] = e;
    muscle::FiberProperties properties;
    properties.force_velocity = false;
    fibers.emplace(muscle::make_edge_fibers(body->mesh(), elements, fiber_axis, 2e5, muscle::ForceSplit::series, 0.0),
                   properties);
    activation = activation_level;
  }

  model::MuscleSystem system() const {
    return model::MuscleSystem(*body, *operators, fibers, muscle::TendonSet(),
                               muscle::Activation(muscle::PiecewiseLinear::constant(activation)));
  }

  contact::ContactBody contact_body(std::string name, int first_node) const {
    contact::ContactBody b;
    b.name = std::move(name);
    b.first_node = first_node;
    b.rest_positions = Eigen::Map<const Eigen::VectorXd>(body->mesh().nodes.data(), body->mesh().num_dofs());
    b.faces = fem::boundary_faces(body->mesh());
    return b;
  }
};

/// A bar along x under a bar along y that crosses it `gap` cm above
/// (negative: pressed in), both held at their ends; the upper's fibers at
/// `activation`.
struct Crossing {
  Muscle lower, upper;
  explicit Crossing(double gap, double activation = 0.0)
      : lower({6.0, 1.0, 1.0}, {4, 1, 1}, {-3.0, -0.5, 0.0}, {"XMIN", "XMAX"}, 0, 0.0, 2e5),
        upper({1.0, 6.0, 1.0}, {1, 4, 1}, {-0.5, -3.0, 1.0 + gap}, {"YMIN", "YMAX"}, 1, activation) {}

  std::shared_ptr<const contact::MuscleContact> contact(double stiffness, double margin, double damping) const {
    return std::make_shared<const contact::MuscleContact>(
        std::vector<contact::ContactBody>{lower.contact_body("lower", 0),
                                          upper.contact_body("upper", lower.body->mesh().num_nodes())},
        contact::PenaltyLaw{stiffness, margin}, damping);
  }
};

}  // namespace

TEST(MultiMuscleSystem, TangentsMatchFiniteDifferencesWithContactAndASharedJoint) {
  const Crossing crossing(-0.03, 0.3);
  model::SharedJoint joint;
  joint.body.joint.hinge = Eigen::Vector3d(0.0, 0.0, -4.0);
  joint.body.joint.axis = Eigen::Vector3d(1.0, 0.2, 0.0).normalized();
  joint.body.mass = 300.0;
  joint.body.inertia = 4e4;
  joint.body.hand = Eigen::Vector3d(0.0, 3.0, -8.0);
  joint.body.damping = 1e3;
  joint.gravity = Eigen::Vector3d(0.0, 0.0, -980.0);
  joint.initial_angle = 0.1;
  // both muscles' free ends tied to the body, each to its own insertion
  // (faces with free nodes: the bars are held at their ends)
  for (const auto& [muscle, set, insertion] : {std::tuple{0, "ZMIN", Eigen::Vector3d(0.5, 0.0, -3.0)},
                                               std::tuple{1, "ZMAX", Eigen::Vector3d(0.0, 0.5, 5.0)}}) {
    const Muscle& m = muscle == 0 ? crossing.lower : crossing.upper;
    model::MuscleInsertion tendons;
    tendons.muscle = muscle;
    tendons.insertion = insertion;
    for (int node : m.body->mesh().node_sets.at(set)) {
      tendons.nodes.push_back(node);
      tendons.rest_lengths.push_back(0.9 * (insertion - m.body->mesh().nodes.row(node).transpose()).norm());
      tendons.max_forces.push_back(5e4);
    }
    // their own damping (Kelvin-Voigt, muscle/tendon.hpp)
    tendons.damping_ratio = 0.7;
    tendons.node_masses = m.body->lumped_node_masses(tendons.nodes);
    joint.insertions.push_back(tendons);
  }
  std::vector<model::MuscleSystem> muscles;
  muscles.push_back(crossing.lower.system());
  muscles.push_back(crossing.upper.system());
  const model::MultiMuscleSystem system(std::move(muscles), crossing.contact(3e4, 0.05, 20.0), joint);
  const int n = system.size();
  ASSERT_EQ(n, crossing.lower.body->dofs().num_free() + crossing.upper.body->dofs().num_free() + 1);

  std::mt19937 random(5);
  std::uniform_real_distribution<double> small(-0.01, 0.01);
  Eigen::VectorXd u(n), v(n);
  for (int i = 0; i < n; ++i) u[i] = small(random), v[i] = 50.0 * small(random);
  u[n - 1] = 0.05;
  v[n - 1] = 30.0;
  ASSERT_GT(system.deepest_penetration(u), 0.0);

  solve::SparseMatrix stiffness = system.mass(), damping = system.mass();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  system.tangents(0.0, u, zero, stiffness, damping);
  EXPECT_GT(system.pattern_revision(), 0);  // the contact pairs joined the pattern
  EXPECT_EQ(stiffness.nonZeros(), system.mass().nonZeros());
  Eigen::MatrixXd fd_k(n, n), fd_d(n, n);
  Eigen::VectorXd plus(n), minus(n);
  const double h = 1e-7, hv = 1e-5;
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd up = u, um = u, vp = zero, vm = zero;
    up[j] += h, um[j] -= h, vp[j] += hv, vm[j] -= hv;
    system.force(0.0, up, zero, plus);
    system.force(0.0, um, zero, minus);
    fd_k.col(j) = -(plus - minus) / (2 * h);
    system.force(0.0, u, vp, plus);
    system.force(0.0, u, vm, minus);
    fd_d.col(j) = -(plus - minus) / (2 * hv);
  }
  const Eigen::MatrixXd k = Eigen::MatrixXd(stiffness), d = Eigen::MatrixXd(damping);
  const double k_error = (k - fd_k).cwiseAbs().maxCoeff() / fd_k.cwiseAbs().maxCoeff();
  const double d_error = (d - fd_d).cwiseAbs().maxCoeff() / fd_d.cwiseAbs().maxCoeff();
  const int split = crossing.lower.body->dofs().num_free();
  const double cross = fd_k.block(0, split, split, n - 1 - split).cwiseAbs().maxCoeff() / fd_k.cwiseAbs().maxCoeff();
  // the joint's row: both muscles' insertion nodes couple with the angle
  const double joint_row = fd_k.row(n - 1).head(n - 1).cwiseAbs().maxCoeff();
  EXPECT_GT(fd_k.row(n - 1).head(split).cwiseAbs().maxCoeff(), 1e-3 * joint_row);
  EXPECT_GT(fd_k.row(n - 1).segment(split, n - 1 - split).cwiseAbs().maxCoeff(), 1e-3 * joint_row);
  // ... in the damping too: the insertion tendons' own, (dT/dl') g g^T
  const double joint_damping_row = fd_d.row(n - 1).head(n - 1).cwiseAbs().maxCoeff();
  EXPECT_GT(fd_d.row(n - 1).head(split).cwiseAbs().maxCoeff(), 1e-3 * joint_damping_row);
  EXPECT_GT(fd_d.row(n - 1).segment(split, n - 1 - split).cwiseAbs().maxCoeff(), 1e-3 * joint_damping_row);
  EXPECT_GT(joint_damping_row, 0.0);
  std::printf("|K - FD| / |K| %.1e, |D - FD| / |D| %.1e; the muscles' cross block %.2e of |K|\n", k_error, d_error, cross);
  EXPECT_LT(k_error, 1e-5);
  EXPECT_LT(d_error, 1e-6);
  EXPECT_GT(cross, 1e-4);

  // D at a moving state, the tendons stretching and shortening (the viscous
  // part's smooth limit included); v drives the joint fast enough that some do
  system.tangents(0.0, u, v, stiffness, damping);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd vp = v, vm = v;
    vp[j] += hv, vm[j] -= hv;
    system.force(0.0, u, vp, plus);
    system.force(0.0, u, vm, minus);
    fd_d.col(j) = -(plus - minus) / (2 * hv);
  }
  const double moving_error = (Eigen::MatrixXd(damping) - fd_d).cwiseAbs().maxCoeff() / fd_d.cwiseAbs().maxCoeff();
  std::printf("moving: |D - FD| / |D| %.1e\n", moving_error);
  EXPECT_LT(moving_error, 1e-6);
}

TEST(MultiMuscleSystem, AMuscleFallingOntoAnotherGrowsThePatternAndContactSumsToZero) {
  const Crossing crossing(0.3);  // apart at first
  std::vector<model::MuscleSystem> muscles;
  muscles.push_back(crossing.lower.system());
  muscles.push_back(crossing.upper.system());
  const model::MultiMuscleSystem system(std::move(muscles), crossing.contact(5e5, 0.05, 150.0), std::nullopt);
  EXPECT_EQ(system.pattern_revision(), 0);
  solve::IntegratorOptions options;
  options.rtol = 1e-5;
  options.atol = 1e-7;
  solve::CvodeIntegrator integrator(system, options);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(system.size());
  integrator.initialize(0.0, zero, zero);
  Eigen::VectorXd u, v;
  double deepest = 0.0, worst_sum = 0.0;
  int touching = 0;
  for (int k = 1; k <= 12; ++k) {
    integrator.solution_at(0.025 * k, u, v);
    const Eigen::VectorXd f = system.contact_forces(u, v);
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    double magnitude = 0.0;
    for (int node = 0; node < system.num_nodes(); ++node) {
      total += f.segment<3>(3 * node);
      magnitude += f.segment<3>(3 * node).norm();
    }
    if (magnitude > 0.0) {
      ++touching;
      worst_sum = std::max(worst_sum, total.norm() / magnitude);
    }
    deepest = std::max(deepest, system.deepest_penetration(u));
  }
  const auto stats = integrator.stats();
  std::printf("%ld steps, %ld factorisations, %ld Newton and %ld error test failures; pattern grew %d times; "
              "touching at %d of 12 outputs; deepest %.3f cm; |sum f| / sum |f| at worst %.1e\n",
              stats.steps, stats.factorizations, stats.newton_conv_fails, stats.error_test_fails, system.pattern_revision(),
              touching, deepest, worst_sum);
  EXPECT_GT(touching, 3);
  EXPECT_GT(system.pattern_revision(), 0);
  EXPECT_LT(worst_sum, 1e-13);
}
