// The reduced model's element cubature ([reduction] cubature_tolerance,
// model/muscle_cubature.hpp, solve/reduced_cubature.hpp) against the exact
// projection of the full mesh's forces: every element at weight 1 is that
// projection to round-off (force and tangents; linear and neo-Hookean
// bodies), the cubature's tangents are the derivatives of its force
// (central differences), the fit meets its tolerance on its samples
// recomputed through the full mesh, and the reduced frog sag with it stays
// within the visual error (1.5e-3 of the length) of the full model.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "model/dynamics.hpp"
#include "frog_sag_scene.hpp"
#include "model/model.hpp"
#include "model/muscle_cubature.hpp"
#include "model/reduced_model.hpp"
#include "scene/scene.hpp"
#include "util/errors.hpp"

using namespace myofem;

namespace {

using testing_support::write_scene;
using testing_support::frog_sag;

struct Reduced {
  scene::Scene scene;
  model::Model model;
  model::Dynamics dynamics;
  explicit Reduced(const std::string& path)
      : scene(scene::load_scene(path)), model(model::build_model(scene, scene.simulation.duration)), dynamics(model) {}
  const solve::ProjectedSystem& system() const { return dynamics.reduced()->system(); }
  const model::MuscleSystem& muscle() const { return dynamic_cast<const model::MuscleSystem&>(system().full()); }
};

/// A state near the equilibrium: q_eq + a random combination (fixed seed) of relative size `size`.
Eigen::VectorXd near(const Eigen::VectorXd& centre, double size, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd q = centre;
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] += size * (std::abs(centre[i]) + 1e-3) * normal(generator);
  return q;
}

/// The coordinates of the reduced equilibrium of the muscle at `activation`.
Eigen::VectorXd equilibrium(const Reduced& reduced, double activation) {
  const model::MuscleSystem system = reduced.model.system_with_activation(activation);
  const double scale = std::max(1.0, reduced.model.max_isometric_force);
  const model::ReducedModel& model = *reduced.dynamics.reduced();
  return model.basis().coordinates_of(model::reduced_equilibrium(
      system, &system, model.basis(), Eigen::VectorXd::Zero(system.size()), scale));
}

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

}  // namespace

TEST(MuscleCubature, EveryElementAtWeightOneIsTheExactProjection) {
  for (const std::string material : {"linear", "neo_hookean"}) {
    const Reduced reduced(write_scene(material + ".toml", frog_sag(material, "duration = 3.0", "[reduction]\nmodes = 20\n")));
    const solve::ProjectedSystem& exact = reduced.system();
    const model::MuscleElements elements(reduced.muscle());
    EXPECT_EQ(elements.num_fibers(), reduced.muscle().fibers()->num_fibers());
    EXPECT_EQ(elements.num_bricks(), material == "linear" ? 0 : 4);
    EXPECT_EQ(elements.num_tendons(), 8);
    const solve::ReducedCubature every(elements, exact.basis(), solve::every_element(elements));
    solve::ProjectedSystem cubature(reduced.muscle(), exact.basis(), &reduced.muscle());
    cubature.set_cubature(&every);
    const Eigen::VectorXd sag = equilibrium(reduced, 0.0);
    for (double time : {0.5, 2.0})  // relaxed, fully active
      for (unsigned seed : {1u, 2u}) {
        const Eigen::VectorXd q = near(sag, 0.3, seed), rates = near(Eigen::VectorXd::Zero(q.size()), 20.0, seed + 10);
        Eigen::VectorXd f_exact(q.size()), f_cubature(q.size());
        exact.force(time, q, rates, f_exact);
        cubature.force(time, q, rates, f_cubature);
        EXPECT_LT(relative(f_cubature, f_exact), 1e-11) << material << " t " << time;
        Eigen::MatrixXd k_exact, d_exact, k_cubature, d_cubature;
        exact.dense_tangents(time, q, rates, k_exact, d_exact);
        cubature.dense_tangents(time, q, rates, k_cubature, d_cubature);
        EXPECT_LT(relative(k_cubature, k_exact), 1e-11) << material << " t " << time;
        EXPECT_LT(relative(d_cubature, d_exact), 1e-11) << material << " t " << time;
      }
  }
}

TEST(MuscleCubature, TangentsAreTheDerivativesOfTheCubatureForce) {
  for (const std::string material : {"linear", "neo_hookean"}) {
    const Reduced reduced(write_scene(
        material + ".toml", frog_sag(material, "duration = 3.0", "[reduction]\nmodes = 20\ncubature_tolerance = 0.05\n")));
    const solve::ProjectedSystem& system = reduced.system();
    ASSERT_NE(system.cubature(), nullptr);
    const model::ReductionSummary& summary = reduced.dynamics.reduced()->summary();
    EXPECT_LT(summary.cubature_kept, summary.cubature_candidates);  // it chose
    const Eigen::Index r = system.size();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(r);
    for (double time : {0.5, 2.0}) {
      const Eigen::VectorXd q = near(equilibrium(reduced, time > 1.5 ? 1.0 : 0.0), 0.02, 3);
      const Eigen::VectorXd rates = near(zero, 2000.0, 5);
      Eigen::MatrixXd k, d;
      // -df/dq at rest rates (the fibers' Rayleigh damping turns with x, left out of the tangent as usual),
      // -df/dq' at moving ones (linear in q' but for the force-velocity curve, whose slope is exact)
      system.dense_tangents(time, q, zero, k, d);
      Eigen::MatrixXd k_fd(r, r), d_fd(r, r);
      Eigen::VectorXd plus(r), minus(r);
      for (Eigen::Index j = 0; j < r; ++j) {
        const double h = 1e-6 * std::max(1.0, std::abs(q[j]));
        Eigen::VectorXd qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        system.force(time, qp, zero, plus);
        system.force(time, qm, zero, minus);
        k_fd.col(j) = -(plus - minus) / (2.0 * h);
      }
      EXPECT_LT(relative(k, k_fd), 1e-5) << material << " t " << time;
      system.dense_tangents(time, q, rates, k, d);
      for (Eigen::Index j = 0; j < r; ++j) {
        const double h = 1e-6 * std::max(1.0, std::abs(rates[j]));
        Eigen::VectorXd vp = rates, vm = rates;
        vp[j] += h;
        vm[j] -= h;
        system.force(time, q, vp, plus);
        system.force(time, q, vm, minus);
        d_fd.col(j) = -(plus - minus) / (2.0 * h);
      }
      EXPECT_LT(relative(d, d_fd), 1e-5) << material << " t " << time;
    }
  }
}

TEST(MuscleCubature, FitMeetsItsToleranceOnItsSamplesThroughTheFullMesh) {
  const double tolerance = 0.02;
  const Reduced reduced(write_scene("cubature.toml", frog_sag("linear", "duration = 3.0",
                                                              "[reduction]\nmodes = 30\ncubature_tolerance = 0.02\n")));
  const model::ReductionSummary& summary = reduced.dynamics.reduced()->summary();
  ASSERT_TRUE(summary.cubature);
  EXPECT_LE(summary.cubature_error, tolerance);
  EXPECT_GT(summary.cubature_kept, 0);
  // the same samples, the exact projection from the whole mesh's remainder
  // (MuscleSystem::remainder_force, not the elements) against the cubature's
  const solve::ProjectedSystem& system = reduced.system();
  const model::MuscleSystem relaxed = reduced.model.system_with_activation(0.0);
  const model::MuscleSystem active = reduced.model.system_with_activation(1.0);
  const model::MuscleElements relaxed_elements(relaxed), active_elements(active);
  const model::ReducedModel& model = *reduced.dynamics.reduced();
  // the equilibria the build found: recomputed here as the reduced ones
  const Eigen::VectorXd zero_full = Eigen::VectorXd::Zero(system.full().size());
  const double scale = std::max(1.0, reduced.model.max_isometric_force);
  const Eigen::VectorXd sag = model::reduced_equilibrium(relaxed, &relaxed, model.basis(), zero_full, scale);
  const Eigen::VectorXd pulled = model::reduced_equilibrium(active, &active, model.basis(), sag, scale);
  const auto samples = model::cubature_samples(model.basis(), sag, pulled, relaxed_elements, active_elements);
  double squared = 0.0;
  int counted = 0;
  for (const solve::CubatureSample& s : samples) {
    const model::MuscleSystem& muscle = s.remainder == &relaxed_elements ? relaxed : active;
    const model::MuscleElements& elements = s.remainder == &relaxed_elements ? relaxed_elements : active_elements;
    Eigen::VectorXd full_force(system.full().size());
    muscle.remainder_force(s.time, system.basis() * s.coordinates, system.basis() * s.rates, full_force);
    // the tendons are exact in both: compare the rest
    solve::CubatureRule tendon_rule;
    for (int e = 0; e < elements.num_elements(); ++e)
      if (elements.exact(e)) {
        tendon_rule.elements.push_back(e);
        tendon_rule.weights.push_back(1.0);
      }
    const solve::ReducedCubature tendons_only(elements, system.basis(), tendon_rule);
    Eigen::VectorXd tendons = Eigen::VectorXd::Zero(system.size());
    tendons_only.add_force(s.time, s.coordinates, s.rates, tendons);
    const Eigen::VectorXd exact = system.basis().transpose() * full_force - tendons;
    const solve::ReducedCubature fitted(elements, system.basis(), system.cubature()->rule());
    Eigen::VectorXd cubature = -tendons;
    fitted.add_force(s.time, s.coordinates, s.rates, cubature);
    if (exact.norm() == 0.0) continue;
    squared += (cubature - exact).squaredNorm() / exact.squaredNorm();
    ++counted;
  }
  ASSERT_GT(counted, 10);
  EXPECT_LE(std::sqrt(squared / counted), tolerance * 1.05);  // the build's equilibria, found again to its tolerance
}

// the test with cubature: within 1.5e-3 of the length of the full model at r = 30
TEST(MuscleCubature, ReducedFrogSagWithCubatureStaysWithinTheVisualErrorOfTheFullModel) {
  const std::string simulation = "duration = 3.0\noutput_interval = 0.01\n";
  const scene::Scene full_scene =
      scene::load_scene(write_scene("full.toml", frog_sag("linear", simulation + "rtol = 1e-8\natol = 1e-9\n", "")));
  const Reduced reduced(write_scene("reduced.toml", frog_sag("linear", simulation + "rtol = 1e-5\natol = 1e-6\n",
                                                             "[reduction]\nmodes = 30\ncubature_tolerance = 0.01\n")));
  ASSERT_NE(reduced.system().cubature(), nullptr);
  const model::Model full_model = model::build_model(full_scene, 3.0);
  const model::Dynamics full_dynamics(full_model);
  std::vector<Eigen::VectorXd> full, cubature;
  full_dynamics.integrate(full_scene.simulation.integrator, 3.0, 0.01,
                          [&](double, const Eigen::VectorXd& u, const Eigen::VectorXd&) { full.push_back(u); });
  reduced.dynamics.integrate(reduced.scene.simulation.integrator, 3.0, 0.01,
                             [&](double, const Eigen::VectorXd& u, const Eigen::VectorXd&) {
                               cubature.push_back(reduced.dynamics.muscle_part(u));
                             });
  ASSERT_EQ(full.size(), cubature.size());
  double error = 0.0, largest = 0.0;
  for (std::size_t k = 0; k < full.size(); ++k) {
    const Eigen::VectorXd a = reduced.model.body->dofs().expand(full[k]);
    const Eigen::VectorXd b = reduced.model.body->dofs().expand(cubature[k]);
    for (Eigen::Index i = 0; i < a.size() / 3; ++i) error = std::max(error, (a - b).segment<3>(3 * i).norm());
    largest = std::max(largest, a.lpNorm<Eigen::Infinity>());
  }
  EXPECT_GT(largest, 1.0);
  EXPECT_LT(error / 6.0, 1.5e-3);
  const auto& s = reduced.dynamics.reduced()->summary();
  std::printf("[ cubature ] %d of %d fibers kept (fit %.3g): largest nodal error %.3g cm = %.3g of the rest length\n",
              s.cubature_kept, s.cubature_candidates, s.cubature_error, error, error / 6.0);
}

// on a finer mesh (2 x 2 x 8 bricks, 144 fibers) it keeps a part of the
// fibers and follows the exact projection on the same basis through the
// fall from rest and the pull. (The frog's 32 fibers all stay at 0.01: one
// fewer, at a fit of 0.022, is 2.7e-3 off; here 0.01 keeps 95 fibers at a
// fit of 0.0075 and is 4.5e-3 off at the end of the pull, 0.003 keeps 96,
// which span the fibers' reduced forces on every sample.)
TEST(MuscleCubature, OnAFinerMeshFewerElementsFollowTheExactProjection) {
  const std::string simulation = "duration = 1.8\noutput_interval = 0.01\nrtol = 1e-6\natol = 1e-7\n";
  auto finer = [](std::string text) {
    return text.replace(text.find("divisions = [1, 1, 4]"), 21, "divisions = [2, 2, 8]");
  };
  const Reduced exact(write_scene("exact.toml", finer(frog_sag("linear", simulation, "[reduction]\nmodes = 30\n"))));
  const Reduced cubature(write_scene(
      "cubature.toml", finer(frog_sag("linear", simulation, "[reduction]\nmodes = 30\ncubature_tolerance = 0.003\n"))));
  const auto& s = cubature.dynamics.reduced()->summary();
  EXPECT_LT(s.cubature_kept, s.cubature_candidates);
  EXPECT_LE(s.cubature_error, 0.01);
  std::vector<Eigen::VectorXd> a, b;
  exact.dynamics.integrate(exact.scene.simulation.integrator, 1.8, 0.01,
                           [&](double, const Eigen::VectorXd& u, const Eigen::VectorXd&) { a.push_back(u); });
  cubature.dynamics.integrate(cubature.scene.simulation.integrator, 1.8, 0.01,
                              [&](double, const Eigen::VectorXd& u, const Eigen::VectorXd&) { b.push_back(u); });
  ASSERT_EQ(a.size(), b.size());
  double error = 0.0;
  std::size_t at = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (Eigen::Index i = 0; i < a[k].size() / 3; ++i)
      if ((a[k] - b[k]).segment<3>(3 * i).norm() > error) {
        error = (a[k] - b[k]).segment<3>(3 * i).norm();
        at = k;
      }
  EXPECT_LT(error / 6.0, 1.5e-3) << "at output " << at;
  std::printf("[ cubature ] %d of %d fibers kept (fit %.3g): %.3g of the rest length from the exact projection\n",
              s.cubature_kept, s.cubature_candidates, s.cubature_error, error / 6.0);
}

TEST(MuscleCubature, RefusesContactWithColliders) {
  // contact: a collider under the frog
  const std::string collider = "[[collider]]\nshape = \"sphere\"\ncenter = [0.0, -2.0, 3.0]\nradius = 1.0\nstiffness = 1e4\n";
  const std::string path = write_scene(
      "contact.toml", frog_sag("linear", "duration = 3.0", collider + "[reduction]\nmodes = 10\ncubature_tolerance = 0.05\n"));
  const scene::Scene scene = scene::load_scene(path);
  const model::Model model = model::build_model(scene, 3.0);
  try {
    const model::Dynamics dynamics(model);
    FAIL() << "contact was not refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cubature_tolerance"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(MuscleCubature, RefusesADynamicJoint) {
  // scenes/biceps_flexion_dynamic.toml with [reduction]: refused before the basis is built
  std::ifstream in(std::string(MYOFEM_SOURCE_DIR) + "/scenes/biceps_flexion_dynamic.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  for (std::size_t at = text.find("../assets/"); at != std::string::npos; at = text.find("../assets/", at))
    text.replace(at, 10, std::string(MYOFEM_SOURCE_DIR) + "/assets/");
  const std::string path = write_scene("jointed.toml", text + "\n[reduction]\nmodes = 5\ncubature_tolerance = 0.01\n");
  const scene::Scene scene = scene::load_scene(path);
  const model::Model model = model::build_model(scene, scene.simulation.duration);
  try {
    const model::Dynamics dynamics(model);
    FAIL() << "a dynamic joint was not refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cubature_tolerance: not with a dynamic [joint]"), std::string::npos) << e.what();
  }
}
