// solve/reduced_cubature's fit_cubature on a chain of nonlinear springs:
// the fit's reported error equals the cubature's error recomputed sample by
// sample through the whole chain's assembled force (not element by
// element), under its tolerance; samples where an element inverts, and
// samples without force, are left out of it; bad samples are refused.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "solve/reduced_cubature.hpp"
#include "util/errors.hpp"
#include "random_matrix.hpp"

namespace solve = myofem::solve;

namespace {

/// Springs between DOFs e - 1 and e (DOF -1 fixed): g_e = -(k_e s + c s^3 + d_e s') [-1, 1] for the stretch s.
/// Element 3 stays exact. An element stretched past `limit` in compression "inverts" (SolverError).
class SpringChain : public solve::ElementRemainder {
 public:
  explicit SpringChain(int n, double limit = 1e300) : m_limit(limit) {
    for (int e = 0; e < n; ++e) m_dofs.push_back({e - 1, e});
  }
  int num_elements() const override { return static_cast<int>(m_dofs.size()); }
  const std::vector<int>& element_dofs(int e) const override { return m_dofs[static_cast<std::size_t>(e)]; }
  bool exact(int e) const override { return e == 3; }
  void element_force(int e, double, const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                     Eigen::VectorXd& force) const override {
    const double s = u[1] - u[0], rate = v[1] - v[0];
    if (s < -m_limit) throw myofem::SolverError("spring " + std::to_string(e) + " inverted");
    const double tension = (1.0 + 0.1 * e) * s + 3.0 * s * s * s + (0.2 + 0.01 * e) * rate;
    force.resize(2);
    force << tension, -tension;
  }
  void element_tangents(int, double, const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::MatrixXd& k,
                        Eigen::MatrixXd& d) const override {
    k.setZero(2, 2);
    d.setZero(2, 2);
  }

  /// The whole chain's force, assembled: sum_e (weight_e) L_e^T g_e over the given elements.
  Eigen::VectorXd assembled(const std::vector<int>& elements, const std::vector<double>& weights,
                            const Eigen::VectorXd& u, const Eigen::VectorXd& v) const {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(u.size()), ue(2), ve(2), fe;
    for (std::size_t k = 0; k < elements.size(); ++k) {
      const std::vector<int>& dofs = m_dofs[static_cast<std::size_t>(elements[k])];
      for (int i = 0; i < 2; ++i) {
        ue[i] = dofs[i] >= 0 ? u[dofs[i]] : 0.0;
        ve[i] = dofs[i] >= 0 ? v[dofs[i]] : 0.0;
      }
      element_force(elements[k], 0.0, ue, ve, fe);
      for (int i = 0; i < 2; ++i)
        if (dofs[i] >= 0) g[dofs[i]] += weights[k] * fe[i];
    }
    return g;
  }

 private:
  std::vector<std::vector<int>> m_dofs;
  double m_limit;
};

using myofem::testing_support::random_matrix;

std::vector<solve::CubatureSample> random_samples(const solve::ElementRemainder& chain, int count, int r) {
  std::vector<solve::CubatureSample> samples;
  for (int s = 0; s < count; ++s)
    samples.push_back({&chain, 0.0, 0.05 * random_matrix(r, 1, 50 + s), 0.3 * random_matrix(r, 1, 90 + s)});
  return samples;
}

/// sqrt(mean over samples of ||Phi^T (g_cubature - g_exact)||^2 / ||Phi^T g_exact||^2), the tendon (exact) excluded
double recomputed_error(const SpringChain& chain, const Eigen::MatrixXd& phi, const solve::CubatureRule& rule,
                        const std::vector<solve::CubatureSample>& samples, int& counted) {
  std::vector<int> candidates, kept;
  std::vector<double> ones, weights;
  for (int e = 0; e < chain.num_elements(); ++e)
    if (!chain.exact(e)) {
      candidates.push_back(e);
      ones.push_back(1.0);
    }
  for (std::size_t k = 0; k < rule.elements.size(); ++k)
    if (!chain.exact(rule.elements[k])) {
      kept.push_back(rule.elements[k]);
      weights.push_back(rule.weights[k]);
    }
  double squared = 0.0;
  counted = 0;
  for (const solve::CubatureSample& s : samples) {
    const Eigen::VectorXd u = phi * s.coordinates, v = phi * s.rates;
    Eigen::VectorXd exact, cubature;
    try {
      exact = phi.transpose() * chain.assembled(candidates, ones, u, v);
      cubature = phi.transpose() * chain.assembled(kept, weights, u, v);
    } catch (const myofem::SolverError&) {
      continue;
    }
    if (exact.norm() == 0.0) continue;
    squared += (cubature - exact).squaredNorm() / exact.squaredNorm();
    ++counted;
  }
  return std::sqrt(squared / counted);
}

}  // namespace

TEST(FitCubature, ItsErrorIsTheCubaturesErrorThroughTheAssembledForceAndMeetsTheTolerance) {
  const int n = 60, r = 6;
  const SpringChain chain(n);
  const Eigen::MatrixXd phi = random_matrix(n, r, 3);
  const auto samples = random_samples(chain, 9, r);
  for (double tolerance : {0.2, 0.05, 0.01}) {
    const solve::CubatureFit fit = solve::fit_cubature(chain, phi, samples, tolerance);
    EXPECT_EQ(fit.num_candidates, n - 1);
    EXPECT_EQ(fit.num_exact, 1);
    EXPECT_EQ(fit.num_samples, 9);
    EXPECT_EQ(fit.num_unphysical, 0);
    EXPECT_GT(fit.num_kept, 0);
    EXPECT_LT(fit.num_kept, n - 1) << tolerance;
    EXPECT_LE(fit.relative_error, tolerance);
    int counted = 0;
    EXPECT_NEAR(recomputed_error(chain, phi, fit.rule, samples, counted), fit.relative_error, 1e-10) << tolerance;
    EXPECT_EQ(counted, 9);
    for (double w : fit.rule.weights) EXPECT_GT(w, 0.0);
  }
}

TEST(FitCubature, LeavesOutSamplesWhereAnElementInvertsAndSamplesWithoutForce) {
  const int n = 60, r = 6;
  const SpringChain chain(n, 5.0);
  const Eigen::MatrixXd phi = random_matrix(n, r, 3);
  auto samples = random_samples(chain, 9, r);
  // far out along the basis: some spring is compressed past the limit
  samples.insert(samples.begin() + 2, {&chain, 0.0, 200.0 * random_matrix(r, 1, 7), Eigen::VectorXd::Zero(r)});
  samples.insert(samples.begin() + 5, {&chain, 0.0, Eigen::VectorXd::Zero(r), Eigen::VectorXd::Zero(r)});  // at rest
  const solve::CubatureFit fit = solve::fit_cubature(chain, phi, samples, 0.02);
  EXPECT_EQ(fit.num_unphysical, 1);
  EXPECT_EQ(fit.num_samples, 9);
  EXPECT_LE(fit.relative_error, 0.02);
  int counted = 0;
  EXPECT_NEAR(recomputed_error(chain, phi, fit.rule, samples, counted), fit.relative_error, 1e-10);
  EXPECT_EQ(counted, 9);
}

TEST(FitCubature, RefusesSamplesOfTheWrongSizeOrWithoutARemainder) {
  const SpringChain chain(10);
  const Eigen::MatrixXd phi = random_matrix(10, 3, 1);
  EXPECT_THROW(solve::fit_cubature(chain, phi, {{&chain, 0.0, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(3)}}, 0.1),
               std::invalid_argument);
  EXPECT_THROW(solve::fit_cubature(chain, phi, {{nullptr, 0.0, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)}}, 0.1),
               std::invalid_argument);
}
