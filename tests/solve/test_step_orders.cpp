// CVODE's steps counted by their order (solve/step_orders.hpp), through the
// integrator on a driven, lightly damped oscillator u'' = -k u - c u' +
// sin(3 t). Properties checked: the counts add up to CVODE's own step count
// across outputs, a restart and a fresh start; they keep to the orders
// CVODE is allowed (max_order 2: none above 2); they are the orders it really
// takes (BDF at rtol 1e-10 on this smooth motion spends most steps at 4 and
// 5, after climbing from order 1 through each; Adams there climbs past
// BDF's top order, 5).

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "solve/cvode_integrator.hpp"
#include "solve/second_order_system.hpp"
#include "solve/step_orders.hpp"

namespace myofem::solve {
namespace {

class DrivenOscillator : public SecondOrderSystem {
 public:
  DrivenOscillator() {
    const std::vector<Eigen::Triplet<double>> entries = {{0, 0, 1.0}};
    m_mass.resize(1, 1);
    m_mass.setFromTriplets(entries.begin(), entries.end());
    m_mass.makeCompressed();
  }
  int size() const override { return 1; }
  const SparseMatrix& mass() const override { return m_mass; }
  void force(double time, const Eigen::VectorXd& u, const Eigen::VectorXd& v, Eigen::VectorXd& f) const override {
    f.resize(1);
    f[0] = -k * u[0] - c * v[0] + std::sin(3.0 * time);
  }
  void tangents(double, const Eigen::VectorXd&, const Eigen::VectorXd&, SparseMatrix& stiffness,
                SparseMatrix& damping) const override {
    stiffness.valuePtr()[0] = k;
    damping.valuePtr()[0] = c;
  }
  bool symmetric_tangents() const override { return true; }

  static constexpr double k = 158.0;  // 2 Hz
  static constexpr double c = 0.5;    // damping ratio 0.02

 private:
  SparseMatrix m_mass;
};

long total(const StepOrderCounts& counts) { return std::accumulate(counts.begin(), counts.end(), 0L); }

long above(const StepOrderCounts& counts, int order) {
  return std::accumulate(counts.begin() + order + 1, counts.end(), 0L);
}

StepOrderCounts run(IntegratorOptions options, double duration, long* steps) {
  const DrivenOscillator system;
  CvodeIntegrator integrator(system, options);
  integrator.initialize(0.0, Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Zero(1));
  Eigen::VectorXd u, v;
  integrator.solution_at(duration, u, v);
  *steps = integrator.stats().steps;
  return integrator.stats().steps_at_order;
}

TEST(StepOrders, AddUpToTheStepsAcrossOutputsRestartsAndFreshStarts) {
  const DrivenOscillator system;
  IntegratorOptions options;
  options.rtol = 1e-6;
  options.atol = 1e-9;
  CvodeIntegrator integrator(system, options);
  integrator.initialize(0.0, Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Zero(1));
  Eigen::VectorXd u, v;
  for (double t = 0.1; t < 1.05; t += 0.1) {
    integrator.solution_at(t, u, v);
    EXPECT_EQ(total(integrator.stats().steps_at_order), integrator.stats().steps) << "at t = " << t;
  }
  const long before_restart = integrator.stats().steps;
  EXPECT_GT(before_restart, 50);
  EXPECT_EQ(integrator.stats().steps_at_order[0], 0);

  integrator.reinitialize(1.0, u, v);  // a restart keeps the counts, as it keeps the steps
  integrator.solution_at(2.0, u, v);
  EXPECT_GT(integrator.stats().steps, before_restart);
  EXPECT_EQ(total(integrator.stats().steps_at_order), integrator.stats().steps);

  integrator.initialize(0.0, Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Zero(1));  // a fresh start clears both
  integrator.solution_at(0.5, u, v);
  EXPECT_LT(integrator.stats().steps, before_restart);
  EXPECT_EQ(total(integrator.stats().steps_at_order), integrator.stats().steps);
}

TEST(StepOrders, KeepToTheMaximumOrder) {
  IntegratorOptions options;
  options.rtol = 1e-8;
  options.atol = 1e-11;
  options.max_order = 2;
  long steps = 0;
  const StepOrderCounts counts = run(options, 2.0, &steps);
  EXPECT_EQ(total(counts), steps);
  EXPECT_EQ(above(counts, 2), 0);
  EXPECT_GT(counts[2], steps / 2);  // BDF2 takes most of them
}

TEST(StepOrders, AreTheOrdersCvodeTakes) {
  IntegratorOptions options;
  options.rtol = 1e-10;
  options.atol = 1e-13;
  long bdf_steps = 0;
  const StepOrderCounts bdf = run(options, 2.0, &bdf_steps);
  EXPECT_EQ(total(bdf), bdf_steps);
  EXPECT_EQ(above(bdf, 5), 0);                 // BDF's top order
  EXPECT_GT(bdf[4] + bdf[5], bdf_steps / 2);   // a tight tolerance on smooth motion: high orders
  for (int order = 1; order <= 5; ++order)      // from the start at order 1, one order a step at most
    EXPECT_GT(bdf[static_cast<std::size_t>(order)], 0) << "order " << order;

  options.method = IntegratorOptions::Method::adams;
  long adams_steps = 0;
  const StepOrderCounts adams = run(options, 2.0, &adams_steps);
  EXPECT_EQ(total(adams), adams_steps);
  EXPECT_GT(above(adams, 5), adams_steps / 2);  // Adams goes up to 12
  EXPECT_GT(adams[1], 0);
  EXPECT_GT(adams[2], 0);
}

}  // namespace
}  // namespace myofem::solve
