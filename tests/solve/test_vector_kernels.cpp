// Our N_Vector kernels against the SUNDIALS serial vector's own operations
// (the library's, on the same data), through SUNDIALS' generic calls (what
// CVODE calls), and an integration with them against one without.

#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solve/cvode_integrator.hpp"
#include "solve/sundials_handles.hpp"
#include "solve/vector_kernels.hpp"

namespace myofem::solve {
namespace {

constexpr long length = 37;  // odd: the vectorised loops' remainders too

// library and ours: vectors of the same values
struct Pair {
  Pair(SUNContext context, const Eigen::VectorXd& values)
      : library(make_serial_vector(length, context)), ours(make_serial_vector(length, context)) {
    install_vector_kernels(ours.get());
    set(values);
  }
  void set(const Eigen::VectorXd& values) {
    serial_view(library.get()) = values;
    serial_view(ours.get()) = values;
  }
  Eigen::VectorXd library_values() { return serial_view(library.get()); }
  Eigen::VectorXd our_values() { return serial_view(ours.get()); }
  SunVector library, ours;
};

Eigen::VectorXd values(int seed, double shift = 0.0) {
  Eigen::VectorXd v(length);
  for (long i = 0; i < length; ++i) v[i] = std::sin(1.7 * (i + 1) * (seed + 1)) + shift;
  return v;
}

void expect_near(const Eigen::VectorXd& ours, const Eigen::VectorXd& library, const char* what) {
  EXPECT_LE((ours - library).lpNorm<Eigen::Infinity>(), 1e-14 * (1.0 + library.lpNorm<Eigen::Infinity>())) << what;
}

TEST(VectorKernels, MatchTheSerialVectorsOwnOperations) {
  const SunContext context = make_context();
  Pair x(context.get(), values(1)), y(context.get(), values(2)), z(context.get(), values(3));
  Pair w(context.get(), values(4, 2.0)), id(context.get(), values(5));  // weights > 0; a mask of either sign
  ASSERT_NE(x.library.get()->ops->nvlinearsum, x.ours.get()->ops->nvlinearsum);

  auto each = [&](auto&& operation, const char* what) {
    z.set(values(3));
    operation(x.library.get(), y.library.get(), z.library.get());
    operation(x.ours.get(), y.ours.get(), z.ours.get());
    expect_near(z.our_values(), z.library_values(), what);
  };
  // every coefficient pattern the serial vector treats apart, and z aliasing x
  for (const auto& [a, b] : std::vector<std::pair<double, double>>{{1, 1}, {1, -1}, {-1, 1}, {2, 2}, {2, -2}, {0.3, -1.7}})
    each([a = a, b = b](N_Vector p, N_Vector q, N_Vector r) { N_VLinearSum(a, p, b, q, r); }, "linear sum");
  each([](N_Vector p, N_Vector q, N_Vector) { N_VLinearSum(0.5, p, -2.0, q, p); }, "linear sum into x");
  x.set(values(1));
  each([](N_Vector, N_Vector, N_Vector r) { N_VConst(0.25, r); }, "const");
  each([](N_Vector p, N_Vector q, N_Vector r) { N_VProd(p, q, r); }, "prod");
  each([](N_Vector p, N_Vector q, N_Vector r) { N_VDiv(p, q, r); }, "div");
  each([](N_Vector p, N_Vector, N_Vector r) { N_VScale(-3.0, p, r); }, "scale");
  each([](N_Vector p, N_Vector, N_Vector r) { N_VAbs(p, r); }, "abs");
  each([](N_Vector p, N_Vector, N_Vector r) { N_VInv(p, r); }, "inv");
  each([](N_Vector p, N_Vector, N_Vector r) { N_VAddConst(p, 0.7, r); }, "add const");

  auto reduction = [&](auto&& operation, const char* what) {
    const double library = operation(x.library.get(), w.library.get(), id.library.get());
    const double ours = operation(x.ours.get(), w.ours.get(), id.ours.get());
    EXPECT_NEAR(ours, library, 1e-14 * (1.0 + std::abs(library))) << what;
  };
  reduction([](N_Vector p, N_Vector q, N_Vector) { return N_VDotProd(p, q); }, "dot");
  reduction([](N_Vector p, N_Vector, N_Vector) { return N_VMaxNorm(p); }, "max norm");
  reduction([](N_Vector p, N_Vector q, N_Vector) { return N_VWrmsNorm(p, q); }, "wrms norm");
  reduction([](N_Vector p, N_Vector q, N_Vector m) { return N_VWrmsNormMask(p, q, m); }, "wrms norm mask");
  reduction([](N_Vector p, N_Vector, N_Vector) { return N_VMin(p); }, "min");
  reduction([](N_Vector p, N_Vector q, N_Vector) { return N_VWL2Norm(p, q); }, "wl2 norm");
  reduction([](N_Vector p, N_Vector, N_Vector) { return N_VL1Norm(p); }, "l1 norm");
  reduction([](N_Vector p, N_Vector q, N_Vector) { return N_VWSqrSumLocal(p, q); }, "wsqrsum local");
  reduction([](N_Vector p, N_Vector q, N_Vector m) { return N_VWSqrSumMaskLocal(p, q, m); }, "wsqrsum mask local");

  // the fused operations against the library's generic forms (ours are one
  // pass), z aliasing the first vector as CVODE's Nordsieck updates do
  for (int count = 1; count <= 5; ++count) {
    std::vector<Pair> vectors;
    for (int i = 0; i < count; ++i) vectors.emplace_back(context.get(), values(10 + i));
    std::vector<double> c;
    for (int i = 0; i < count; ++i) c.push_back(0.5 - 0.3 * i);
    for (const bool into_first : {false, true}) {
      for (int i = 0; i < count; ++i) vectors[i].set(values(10 + i));
      z.set(values(3));
      std::vector<N_Vector> library, ours;
      for (auto& v : vectors) library.push_back(v.library.get()), ours.push_back(v.ours.get());
      EXPECT_EQ(N_VLinearCombination(count, c.data(), library.data(), into_first ? library[0] : z.library.get()), 0);
      EXPECT_EQ(N_VLinearCombination(count, c.data(), ours.data(), into_first ? ours[0] : z.ours.get()), 0);
      if (into_first)
        expect_near(vectors[0].our_values(), vectors[0].library_values(), "linear combination into X[0]");
      else
        expect_near(z.our_values(), z.library_values(), "linear combination");
    }
    std::vector<Pair> sums;
    for (int i = 0; i < count; ++i) sums.emplace_back(context.get(), values(20 + i));
    std::vector<N_Vector> y_library, y_ours, z_library, z_ours;
    for (int i = 0; i < count; ++i) {
      y_library.push_back(vectors[i].library.get());
      y_ours.push_back(vectors[i].ours.get());
      z_library.push_back(sums[i].library.get());
      z_ours.push_back(sums[i].ours.get());
    }
    EXPECT_EQ(N_VScaleAddMulti(count, c.data(), x.library.get(), y_library.data(), z_library.data()), 0);
    EXPECT_EQ(N_VScaleAddMulti(count, c.data(), x.ours.get(), y_ours.data(), z_ours.data()), 0);
    for (auto& s : sums) expect_near(s.our_values(), s.library_values(), "scale add multi");
  }
}

TEST(VectorKernels, ClonesCarryThemAndOtherVectorsAreRefused) {
  const SunContext context = make_context();
  const SunVector v = make_serial_vector(4, context.get());
  install_vector_kernels(v.get());
  const SunVector clone(N_VClone(v.get()));
  EXPECT_EQ(clone.get()->ops->nvwrmsnorm, v.get()->ops->nvwrmsnorm);
  EXPECT_EQ(clone.get()->ops->nvlinearcombination, v.get()->ops->nvlinearcombination);
  EXPECT_NE(clone.get()->ops->nvlinearcombination, nullptr);
  EXPECT_THROW(install_vector_kernels(nullptr), std::invalid_argument);
}

// a damped oscillator pair, M = I: CVODE with our kernels follows the same
// solution as with the library's
class TwoOscillators : public SecondOrderSystem {
 public:
  TwoOscillators() {
    // every entry stored: the tangents share the mass' pattern
    const std::vector<Eigen::Triplet<double>> entries = {{0, 0, 1.0}, {1, 0, 0.0}, {0, 1, 0.0}, {1, 1, 1.0}};
    m_mass.resize(2, 2);
    m_mass.setFromTriplets(entries.begin(), entries.end());
    m_mass.makeCompressed();
  }
  int size() const override { return 2; }
  const SparseMatrix& mass() const override { return m_mass; }
  void force(double time, const Eigen::VectorXd& u, const Eigen::VectorXd& v, Eigen::VectorXd& f) const override {
    f.resize(2);
    f[0] = -400.0 * u[0] - 0.4 * v[0] + 10.0 * std::cos(3.0 * time) - 50.0 * u[0] * u[0] * u[0];
    f[1] = -2500.0 * u[1] - 2.0 * v[1] + 100.0 * u[0];
  }
  void tangents(double, const Eigen::VectorXd& u, const Eigen::VectorXd&, SparseMatrix& k,
                SparseMatrix& d) const override {
    // column-major values of the full 2 x 2 pattern
    const double stiffness[] = {400.0 + 150.0 * u[0] * u[0], -100.0, 0.0, 2500.0};
    const double damping[] = {0.4, 0.0, 0.0, 2.0};
    std::copy_n(stiffness, 4, k.valuePtr());
    std::copy_n(damping, 4, d.valuePtr());
  }
  bool symmetric_tangents() const override { return false; }

 private:
  SparseMatrix m_mass;
};

TEST(VectorKernels, CvodeFollowsTheSameSolutionWithThem) {
  const TwoOscillators system;
  std::vector<Eigen::VectorXd> ends;
  std::vector<long> steps;
  for (const bool own : {false, true}) {
    IntegratorOptions options;
    options.rtol = 1e-9;
    options.atol = 1e-11;
    options.own_vector_kernels = own;
    CvodeIntegrator integrator(system, options);
    integrator.initialize(0.0, Eigen::Vector2d(0.1, -0.05), Eigen::Vector2d(0.0, 1.0));
    Eigen::VectorXd u, v;
    integrator.solution_at(2.0, u, v);
    ends.push_back(u);
    steps.push_back(integrator.stats().steps);
  }
  EXPECT_GT(steps[1], 100);
  EXPECT_NEAR(static_cast<double>(steps[1]), static_cast<double>(steps[0]), 0.05 * steps[0]);
  EXPECT_LT((ends[1] - ends[0]).lpNorm<Eigen::Infinity>(), 1e-6 * ends[0].lpNorm<Eigen::Infinity>());
}

}  // namespace
}  // namespace myofem::solve
