/// Large-deformation materials of the 20-node brick: the neo-Hookean law, the
/// total-Lagrangian neo-Hookean and corotational element kernels and their
/// global assembly (fem/hyperelastic, fem/nonlinear_element,
/// fem/nonlinear_elasticity). Checks: rigid-motion invariance, the linear
/// limit, tangents against central differences, and static NLGEOM solutions
/// against CalculiX (tests/data/ccx_hyperelastic, made by
/// tools/ccx_hyperelastic_reference.py).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fem/box_mesh.hpp"
#include "fem/elastic_body.hpp"
#include "fem/hyperelastic.hpp"
#include "fem/inp_reader.hpp"
#include "fem/linear_elastic.hpp"
#include "fem/nonlinear_elasticity.hpp"
#include "util/errors.hpp"

namespace myofem::fem {
namespace {

using Model = NonlinearModel;
constexpr double youngs = 1000.0;  // dyne/cm^2, the paper's muscle
constexpr double poisson = 0.45;
constexpr double pi = 3.14159265358979323846;

/// Deterministic values in [-1, 1] (a fixed LCG, the same on every platform).
class Noise {
 public:
  explicit Noise(unsigned seed) : m_state(seed) {}
  double next() {
    m_state = m_state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(m_state >> 11) / static_cast<double>(1ULL << 52) - 1.0;
  }

 private:
  unsigned long long m_state;
};

/// A box mesh mapped through a smooth nonlinear map (curved, non-affine
/// elements) with every node then moved by up to `amplitude` (cm) per direction.
Mesh distorted_box(const Eigen::Vector3d& size, const Eigen::Vector3i& divisions, double amplitude,
                   unsigned seed) {
  Mesh mesh = generate_box(size, divisions);
  Noise noise(seed);
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const Eigen::Vector3d x = mesh.nodes.row(n).transpose();
    mesh.nodes(n, 0) += 0.08 * std::sin(1.3 * x[2]) + 0.05 * x[1] * x[1];
    mesh.nodes(n, 1) += 0.06 * std::sin(2.0 * x[0] + x[2]);
    mesh.nodes(n, 2) += 0.05 * x[0] * x[1];
    for (int d = 0; d < 3; ++d) mesh.nodes(n, d) += amplitude * noise.next();
  }
  return mesh;
}

/// Full displacement of the map X -> Q X + t.
Eigen::VectorXd rigid_displacement(const Mesh& mesh, const Eigen::Matrix3d& rotation,
                                   const Eigen::Vector3d& translation) {
  Eigen::VectorXd u(mesh.num_dofs());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const Eigen::Vector3d x = mesh.nodes.row(n).transpose();
    u.segment<3>(3 * n) = rotation * x + translation - x;
  }
  return u;
}

/// Full displacement of a smooth large deformation: a rotation, a stretch
/// and a bending-like field, plus a little noise.
Eigen::VectorXd large_displacement(const Mesh& mesh, double scale, unsigned seed) {
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, 0.5).normalized()).toRotationMatrix();
  Noise noise(seed);
  Eigen::VectorXd u(mesh.num_dofs());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const Eigen::Vector3d x = mesh.nodes.row(n).transpose();
    Eigen::Vector3d y(1.2 * x[0] + 0.1 * x[2] * x[2], 0.9 * x[1] + 0.2 * x[0] * x[2], 1.1 * x[2]);
    y = rotation * y;
    for (int d = 0; d < 3; ++d) y[d] += 0.005 * noise.next();
    u.segment<3>(3 * n) = scale * (y - x);
  }
  return u;
}

const char* model_name(Model model) {
  return model == Model::neo_hookean ? "neo_hookean" : "corotational";
}

// ---------------------------------------------------------------------------
// the law

TEST(NeoHookeanLaw, ParametersAndSmallStrainLimit) {
  const NeoHookean law = neo_hookean_from_youngs(youngs, poisson);
  const Lame lame = lame_parameters(youngs, poisson);
  EXPECT_NEAR(law.c10, 0.5 * lame.mu, 1e-12 * lame.mu);
  EXPECT_NEAR(2.0 / law.d1, lame.lambda + 2.0 * lame.mu / 3.0, 1e-9 * lame.lambda);
  VoigtMatrix tangent;
  ASSERT_TRUE(neo_hookean_tangent(law, Eigen::Matrix3d::Identity(), tangent));
  const ElasticityMatrix hooke = isotropic_elasticity(youngs, poisson);
  EXPECT_LT((tangent - hooke).cwiseAbs().maxCoeff(), 1e-12 * hooke.cwiseAbs().maxCoeff());
  Eigen::Matrix3d stress;
  ASSERT_TRUE(neo_hookean_stress(law, Eigen::Matrix3d::Identity(), stress));
  EXPECT_LT(stress.norm(), 1e-12 * youngs);
  double energy = 1.0;
  ASSERT_TRUE(neo_hookean_energy(law, Eigen::Matrix3d::Identity(), energy));
  EXPECT_EQ(energy, 0.0);
}

TEST(NeoHookeanLaw, StressAndTangentMatchFiniteDifferences) {
  const NeoHookean law = neo_hookean_from_youngs(youngs, poisson);
  Eigen::Matrix3d f;
  f << 1.3, 0.2, -0.1, 0.05, 0.8, 0.3, -0.2, 0.1, 1.1;
  Eigen::Matrix3d stress;
  VoigtMatrix tangent;
  ASSERT_TRUE(neo_hookean_stress(law, f, stress));
  ASSERT_TRUE(neo_hookean_tangent(law, f, tangent));

  // first Piola P = F S = dW/dF
  const double h = 1e-6;
  Eigen::Matrix3d piola_fd;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Eigen::Matrix3d fp = f, fm = f;
      fp(i, j) += h;
      fm(i, j) -= h;
      double wp = 0.0, wm = 0.0;
      ASSERT_TRUE(neo_hookean_energy(law, fp, wp));
      ASSERT_TRUE(neo_hookean_energy(law, fm, wm));
      piola_fd(i, j) = (wp - wm) / (2.0 * h);
    }
  const Eigen::Matrix3d piola = f * stress;
  EXPECT_LT((piola_fd - piola).norm(), 1e-7 * piola.norm());

  // dS = C : dE, dE = sym(F^T dF), for a few directions dF
  Noise noise(7);
  for (int trial = 0; trial < 4; ++trial) {
    Eigen::Matrix3d df;
    for (int k = 0; k < 9; ++k) df(k / 3, k % 3) = noise.next();
    Eigen::Matrix3d sp, sm;
    ASSERT_TRUE(neo_hookean_stress(law, f + h * df, sp));
    ASSERT_TRUE(neo_hookean_stress(law, f - h * df, sm));
    const VoigtVector ds_fd = to_voigt((sp - sm) / (2.0 * h));
    const Eigen::Matrix3d de = 0.5 * (f.transpose() * df + df.transpose() * f);
    VoigtVector de_voigt = to_voigt(de);
    de_voigt.tail<3>() *= 2.0;  // engineering shears
    const VoigtVector ds = tangent * de_voigt;
    EXPECT_LT((ds_fd - ds).norm(), 1e-7 * ds.norm()) << "direction " << trial;
  }
}

TEST(NeoHookeanLaw, InvertedPointIsFlagged) {
  const NeoHookean law = neo_hookean_from_youngs(youngs, poisson);
  const Eigen::Matrix3d inverted = Eigen::Vector3d(1.0, 1.0, -0.5).asDiagonal();
  double energy = 0.0;
  Eigen::Matrix3d stress;
  VoigtMatrix tangent;
  EXPECT_FALSE(neo_hookean_energy(law, inverted, energy));
  EXPECT_FALSE(neo_hookean_stress(law, inverted, stress));
  EXPECT_FALSE(neo_hookean_tangent(law, inverted, tangent));
  EXPECT_FALSE(neo_hookean_stress(law, Eigen::Matrix3d::Zero(), stress));
}

TEST(PolarDecomposition, RecoversRotationAndStretch) {
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.3, -1.0, 0.4).normalized()).toRotationMatrix();
  Eigen::Matrix3d stretch;
  stretch << 1.4, 0.1, 0.0, 0.1, 0.7, 0.2, 0.0, 0.2, 1.0;
  Eigen::Matrix3d r, v;
  ASSERT_TRUE(polar_decomposition(stretch * rotation, r, v));
  EXPECT_LT((r - rotation).norm(), 1e-13);
  EXPECT_LT((v - stretch).norm(), 1e-13);
}

// ---------------------------------------------------------------------------
// rigid motions, linear limit, tangents; both models

class NonlinearModels : public ::testing::TestWithParam<Model> {};

TEST_P(NonlinearModels, RigidMotionsGiveNoForce) {
  // a distorted single element and a distorted 2 x 1 x 3 mesh, all DOFs free
  for (const Mesh& mesh : {distorted_box({1.0, 1.2, 0.9}, {1, 1, 1}, 0.05, 1),
                           distorted_box({1.0, 0.8, 2.0}, {2, 1, 3}, 0.01, 2)}) {
    const ElasticBody body(mesh, {youngs, poisson, 1.0}, {});
    const NonlinearElasticity elasticity(body, GetParam());

    // the force of a 10 % stretch sets the scale
    Eigen::VectorXd stretch = Eigen::VectorXd::Zero(mesh.num_dofs());
    for (int n = 0; n < mesh.num_nodes(); ++n) stretch[3 * n + 2] = 0.1 * mesh.nodes(n, 2);
    Eigen::VectorXd force;
    elasticity.internal_force(stretch, force);
    const double scale = force.norm();
    ASSERT_GT(scale, 0.0);

    std::vector<Eigen::Matrix3d> rotations = {
        Eigen::AngleAxisd(pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
        Eigen::AngleAxisd(pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix()};
    Noise noise(3);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d axis(noise.next(), noise.next(), noise.next());
      rotations.push_back(Eigen::AngleAxisd(pi * noise.next(), axis.normalized()).toRotationMatrix());
    }
    double worst = 0.0;
    for (const auto& rotation : rotations) {
      const Eigen::Vector3d translation(3.0 * noise.next(), 3.0 * noise.next(), 3.0 * noise.next());
      elasticity.internal_force(rigid_displacement(mesh, rotation, translation), force);
      worst = std::max(worst, force.norm() / scale);
    }
    std::printf("  %s, %d elements: max |f(rigid)| / |f(10%% stretch)| = %.2e\n",
                model_name(GetParam()), mesh.num_elements(), worst);
    EXPECT_LT(worst, 1e-12);
  }
}

TEST_P(NonlinearModels, SmallStrainsMatchLinearElasticity) {
  const Mesh mesh = distorted_box({1.0, 0.8, 2.0}, {2, 1, 3}, 0.01, 4);
  std::vector<int> fixed;
  for (int n : mesh.node_sets.at("ZMIN"))
    for (int d = 0; d < 3; ++d) fixed.push_back(3 * n + d);
  const ElasticBody body(mesh, {youngs, poisson, 1.0}, fixed);
  const NonlinearElasticity elasticity(body, GetParam());
  Eigen::VectorXd u = 1e-6 * large_displacement(mesh, 1.0, 5);
  for (int dof : fixed) u[dof] = 0.0;
  Eigen::VectorXd force;
  elasticity.internal_force(u, force);
  const Eigen::VectorXd linear = body.stiffness_times(u);
  const double difference = (force - linear).norm() / linear.norm();
  std::printf("  %s: |f(u) - K u| / |K u| = %.2e at |u| ~ 1e-6 cm\n", model_name(GetParam()),
              difference);
  EXPECT_LT(difference, 1e-5);
  EXPECT_GT(difference, 0.0);
}

TEST_P(NonlinearModels, ElementTangentMatchesCentralDifferences) {
  const Mesh mesh = distorted_box({1.0, 1.2, 0.9}, {1, 1, 1}, 0.05, 6);
  const ElasticBody body(mesh, {youngs, poisson, 1.0}, {});
  const NonlinearElasticity elasticity(body, GetParam());
  const Eigen::VectorXd u = large_displacement(mesh, 1.0, 8);

  SparseMatrix tangent = body.assembler().zero_matrix();
  elasticity.add_tangent(u, tangent);
  const Eigen::MatrixXd k = Eigen::MatrixXd(tangent);
  const double h = 1e-6;
  Eigen::MatrixXd k_fd(k.rows(), k.cols());
  Eigen::VectorXd fp, fm;
  for (int j = 0; j < mesh.num_dofs(); ++j) {
    Eigen::VectorXd up = u, um = u;
    up[j] += h;
    um[j] -= h;
    elasticity.internal_force(up, fp);
    elasticity.internal_force(um, fm);
    k_fd.col(j) = (fp - fm) / (2.0 * h);
  }
  const double error = (k_fd - k).cwiseAbs().maxCoeff() / k.cwiseAbs().maxCoeff();
  const double asymmetry = (k - k.transpose()).cwiseAbs().maxCoeff() / k.cwiseAbs().maxCoeff();
  std::printf("  %s: max |K - K_fd| / max |K| = %.2e; asymmetry %.2e\n", model_name(GetParam()),
              error, asymmetry);
  EXPECT_LT(error, 1e-6);
  if (GetParam() == Model::neo_hookean) {
    EXPECT_EQ(asymmetry, 0.0);
  }
}

TEST_P(NonlinearModels, MeshTangentMatchesCentralDifferencesOnFreeDofs) {
  const Mesh mesh = distorted_box({1.0, 0.8, 2.0}, {2, 1, 2}, 0.01, 9);
  std::vector<int> fixed;
  for (int n : mesh.node_sets.at("ZMIN"))
    for (int d = 0; d < 3; ++d) fixed.push_back(3 * n + d);
  const ElasticBody body(mesh, {youngs, poisson, 1.0}, fixed);
  const NonlinearElasticity elasticity(body, GetParam());
  Eigen::VectorXd u = 0.6 * large_displacement(mesh, 1.0, 10);
  for (int dof : fixed) u[dof] = 0.0;

  SparseMatrix tangent = body.assembler().zero_matrix();
  Eigen::VectorXd force = Eigen::VectorXd::Zero(body.dofs().num_free());
  elasticity.add_internal_force_and_tangent(u, force, tangent);
  Eigen::VectorXd force_only;
  elasticity.internal_force(u, force_only);
  EXPECT_EQ((force - force_only).norm(), 0.0);

  const Eigen::MatrixXd k = Eigen::MatrixXd(tangent);
  const double h = 1e-6;
  double error = 0.0;
  Eigen::VectorXd fp, fm;
  const auto& free_to_full = body.dofs().free_to_full();
  for (int j = 0; j < body.dofs().num_free(); ++j) {
    Eigen::VectorXd up = u, um = u;
    up[free_to_full[j]] += h;
    um[free_to_full[j]] -= h;
    elasticity.internal_force(up, fp);
    elasticity.internal_force(um, fm);
    error = std::max(error, ((fp - fm) / (2.0 * h) - k.col(j)).cwiseAbs().maxCoeff());
  }
  error /= k.cwiseAbs().maxCoeff();
  std::printf("  %s, %d elements: max |K - K_fd| / max |K| = %.2e\n", model_name(GetParam()),
              mesh.num_elements(), error);
  EXPECT_LT(error, 1e-6);
}

TEST_P(NonlinearModels, InvertedElementIsReportedWithItsId) {
  const Mesh mesh = generate_box({1.0, 1.0, 2.0}, {1, 1, 2});
  const ElasticBody body(mesh, {youngs, poisson, 1.0}, {});
  const NonlinearElasticity elasticity(body, GetParam());
  // flatten the upper element (id 2) through itself: z -> 2 - 3 (z - 1) above z = 1
  Eigen::VectorXd u = Eigen::VectorXd::Zero(mesh.num_dofs());
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double z = mesh.nodes(n, 2);
    if (z > 1.0) u[3 * n + 2] = (1.0 - 3.0 * (z - 1.0)) - z;
  }
  Eigen::VectorXd force;
  try {
    elasticity.internal_force(u, force);
    FAIL() << "no SolverError";
  } catch (const SolverError& error) {
    EXPECT_NE(std::string(error.what()).find("element 2 inverted (J = "), std::string::npos)
        << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(BothModels, NonlinearModels,
                         ::testing::Values(Model::corotational, Model::neo_hookean),
                         [](const auto& info) { return std::string(model_name(info.param)); });

// ---------------------------------------------------------------------------
// static large-deformation problems against CalculiX (NLGEOM, NEO HOOKE)

/// node id -> (ux, uy, uz) from a node,ux,uy,uz CSV.
std::map<long, Eigen::Vector3d> read_displacements(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::map<long, Eigen::Vector3d> values;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    long id = 0;
    Eigen::Vector3d u;
    if (fields >> id >> u[0] >> u[1] >> u[2]) values[id] = u;
  }
  return values;
}

/// A static problem: fixed DOFs with prescribed final values, nodal loads.
struct StaticProblem {
  std::vector<int> fixed;
  Eigen::VectorXd prescribed;  // full, final values at the fixed DOFs (cm)
  Eigen::VectorXd load;        // full, final nodal forces (dyne)
};

struct NewtonReport {
  int total_iterations = 0;
  int max_iterations = 0;  // in one load step
  std::vector<double> last_step_residuals;
};

/// Load-stepped Newton: at step s the loads and the prescribed displacements
/// are s / num_steps of their final values; iterate to |r| <= 1e-10 of the\n/// step's first residual (or load).
Eigen::VectorXd solve_static(const ElasticBody& body, const NonlinearElasticity& elasticity,
                             const StaticProblem& problem, int num_steps, NewtonReport& report) {
  const DofMap& dofs = body.dofs();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs.num_full());
  const Eigen::VectorXd load_free = dofs.restrict(problem.load);
  Eigen::VectorXd force(dofs.num_free());
  Eigen::SimplicialLDLT<SparseMatrix> ldlt;
  Eigen::SparseLU<SparseMatrix> lu;
  for (int step = 1; step <= num_steps; ++step) {
    const double fraction = static_cast<double>(step) / num_steps;
    for (int dof : problem.fixed) u[dof] = fraction * problem.prescribed[dof];
    const Eigen::VectorXd external = fraction * load_free;
    // reference scale: the external load, or the reaction of the first iterate
    double scale = 0.0;
    report.last_step_residuals.clear();
    int iteration = 0;
    for (;; ++iteration) {
      SparseMatrix tangent = body.assembler().zero_matrix();
      force.setZero();
      elasticity.add_internal_force_and_tangent(u, force, tangent);
      const Eigen::VectorXd residual = external - force;
      if (iteration == 0) scale = std::max(external.norm(), residual.norm());
      report.last_step_residuals.push_back(residual.norm() / scale);
      if (residual.norm() <= 1e-10 * scale) break;
      if (iteration == 30) {
        ADD_FAILURE() << "Newton did not converge in step " << step;
        return u;
      }
      Eigen::VectorXd delta;
      if (elasticity.symmetric_tangent()) {
        ldlt.compute(tangent);
        delta = ldlt.solve(residual);
      } else {
        lu.compute(tangent);
        delta = lu.solve(residual);
      }
      u += dofs.expand(delta);
    }
    report.total_iterations += iteration;
    report.max_iterations = std::max(report.max_iterations, iteration);
  }
  return u;
}

std::vector<int> set_dofs(const Mesh& mesh, const std::string& set, std::vector<int> components) {
  std::vector<int> out;
  for (int n : mesh.node_sets.at(set))
    for (int d : components) out.push_back(3 * n + d);
  return out;
}

/// max_node |u - u_ccx| / max_node |u_ccx|.
double compare_with_ccx(const Mesh& mesh, const Eigen::VectorXd& u, const std::string& csv,
                        double& max_displacement) {
  const auto reference = read_displacements(csv);
  EXPECT_EQ(static_cast<int>(reference.size()), mesh.num_nodes());
  double worst = 0.0;
  max_displacement = 0.0;
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const auto it = reference.find(mesh.node_ids[n]);
    if (it == reference.end()) continue;
    max_displacement = std::max(max_displacement, it->second.norm());
    worst = std::max(worst, (u.segment<3>(3 * n) - it->second).norm());
  }
  return worst / max_displacement;
}

const std::string ccx_dir = std::string(MYOFEM_TEST_DATA_DIR) + "/ccx_hyperelastic/";

/// The ccx bar deck's problem: clamped at FIX, (-1, 0.3, 0) dyne on each TIP node.
StaticProblem bar_problem(const Mesh& mesh) {
  StaticProblem problem;
  problem.fixed = set_dofs(mesh, "FIX", {0, 1, 2});
  problem.prescribed = Eigen::VectorXd::Zero(mesh.num_dofs());
  problem.load = Eigen::VectorXd::Zero(mesh.num_dofs());
  for (int n : mesh.node_sets.at("TIP")) problem.load.segment<3>(3 * n) << -1.0, 0.3, 0.0;
  return problem;
}

// bar: 1 x 1 x 4 bricks, E = 1000, nu = 0.45, clamped at z = 0 (FIX), (-1, 0.3, 0) dyne
// on each TIP node; see tools/ccx_hyperelastic_reference.py
TEST(NonlinearStatics, NeoHookeanBarUnderLargeTipLoadMatchesCalculix) {
  const Mesh mesh = read_inp(ccx_dir + "bar_mesh.inp");
  const StaticProblem problem = bar_problem(mesh);
  const ElasticBody body(mesh, {1000.0, 0.45, 1.0}, problem.fixed);
  const NonlinearElasticity elasticity(body, Model::neo_hookean);
  NewtonReport report;
  const Eigen::VectorXd u = solve_static(body, elasticity, problem, 8, report);
  double umax = 0.0;
  const double difference = compare_with_ccx(mesh, u, ccx_dir + "bar.csv", umax);

  // the tip face turns by tens of degrees: angle between its edge y = 0 (x = 0 -> 1)
  // before and after
  int edge_start = -1, edge_end = -1;
  for (int n : mesh.node_sets.at("TIP")) {
    if (mesh.nodes(n, 1) != 0.0) continue;
    if (mesh.nodes(n, 0) == 0.0) edge_start = n;
    if (mesh.nodes(n, 0) == 1.0) edge_end = n;
  }
  ASSERT_GE(edge_start, 0);
  ASSERT_GE(edge_end, 0);
  const Eigen::Vector3d before = (mesh.nodes.row(edge_end) - mesh.nodes.row(edge_start)).transpose();
  const Eigen::Vector3d after = before + u.segment<3>(3 * edge_end) - u.segment<3>(3 * edge_start);
  const double turn_deg =
      std::acos(before.dot(after) / (before.norm() * after.norm())) * 180.0 / pi;
  std::printf("  bar: max |u| = %.4f cm, tip face turned %.1f deg; %d Newton iterations "
              "(at most %d per step); |u - u_ccx| / max |u_ccx| = %.2e\n",
              umax, turn_deg, report.total_iterations, report.max_iterations, difference);
  EXPECT_GT(turn_deg, 20.0);
  EXPECT_GT(umax, 1.5);
  EXPECT_LT(difference, 1e-5);
}

// block: 2 x 2 x 2 bricks, E = 1000, nu = 0.3, BOTTOM clamped, TOP ux = 0.15, uz = -0.35
TEST(NonlinearStatics, NeoHookeanBlockUnderLargeCompressionMatchesCalculix) {
  const Mesh mesh = read_inp(ccx_dir + "block_mesh.inp");
  StaticProblem problem;
  problem.fixed = set_dofs(mesh, "BOTTOM", {0, 1, 2});
  const auto top = set_dofs(mesh, "TOP", {0, 2});
  problem.fixed.insert(problem.fixed.end(), top.begin(), top.end());
  problem.prescribed = Eigen::VectorXd::Zero(mesh.num_dofs());
  for (int n : mesh.node_sets.at("TOP")) {
    problem.prescribed[3 * n + 0] = 0.15;
    problem.prescribed[3 * n + 2] = -0.35;
  }
  problem.load = Eigen::VectorXd::Zero(mesh.num_dofs());
  const ElasticBody body(mesh, {1000.0, 0.3, 1.0}, problem.fixed);
  const NonlinearElasticity elasticity(body, Model::neo_hookean);
  NewtonReport report;
  const Eigen::VectorXd u = solve_static(body, elasticity, problem, 7, report);
  double umax = 0.0;
  const double difference = compare_with_ccx(mesh, u, ccx_dir + "block.csv", umax);
  std::printf("  block: max |u| = %.4f cm; %d Newton iterations (at most %d per step); "
              "|u - u_ccx| / max |u_ccx| = %.2e\n",
              umax, report.total_iterations, report.max_iterations, difference);
  EXPECT_LT(difference, 1e-5);
}

// the corotational bar: the consistent tangent gives Newton's quadratic convergence
TEST(NonlinearStatics, CorotationalBarNewtonConvergesQuadratically) {
  const Mesh mesh = read_inp(ccx_dir + "bar_mesh.inp");
  const StaticProblem problem = bar_problem(mesh);
  const ElasticBody body(mesh, {1000.0, 0.45, 1.0}, problem.fixed);
  const NonlinearElasticity elasticity(body, Model::corotational);
  NewtonReport report;
  const Eigen::VectorXd u = solve_static(body, elasticity, problem, 8, report);
  std::printf("  corotational bar: %d Newton iterations (at most %d per step); last step residuals",
              report.total_iterations, report.max_iterations);
  for (double r : report.last_step_residuals) std::printf(" %.1e", r);
  std::printf("\n");
  EXPECT_LE(report.max_iterations, 8);
  // moderate strains: the corotational bar lands near the neo-Hookean one
  double umax = 0.0;
  const double difference = compare_with_ccx(mesh, u, ccx_dir + "bar.csv", umax);
  std::printf("  corotational bar vs neo-Hookean ccx: %.2e of max |u|\n", difference);
  EXPECT_LT(difference, 0.1);
}

}  // namespace
}  // namespace myofem::fem
