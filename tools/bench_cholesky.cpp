// Micro-benchmarks of SparseCholesky on the 4,515-DOF bar's reduced Newton
// matrix M + g D + g^2 K (the 4 x 4 x 16 twenty-node box of
// scenes/frog_sag_refined.toml, one end fixed, D = 2 M + 1e-4 K): a numeric
// refactorisation in the analysed pattern, a solve, and an analysis taken
// from another factorisation against one of its own. Not part of ctest.
//   build/tools/myofem_bench_cholesky [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>

#include <vector>

#include "fem/box_mesh.hpp"
#include "fem/elastic_body.hpp"
#include "solve/sparse_cholesky.hpp"

namespace {

using namespace myofem;
using solve::SparseMatrix;

struct Fixture {
  SparseMatrix mass;
  std::vector<SparseMatrix> newton;  // two gammas, one pattern
  Fixture() {
    fem::Mesh mesh = fem::generate_box({1.0, 1.0, 6.0}, {4, 4, 16});
    std::vector<int> fixed;
    for (int n : mesh.node_sets.at("ZMIN"))
      for (int d = 0; d < 3; ++d) fixed.push_back(3 * n + d);
    const fem::ElasticBody body(std::move(mesh), {1e7, 0.45, 1.04}, fixed);
    const SparseMatrix stiffness = body.stiffness();
    mass = body.consistent_mass();
    for (double g : {1e-4, 2e-4}) {
      SparseMatrix a = mass + g * (2.0 * mass + 1e-4 * stiffness) + g * g * stiffness;
      a.makeCompressed();
      newton.push_back(std::move(a));
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void refactorize(benchmark::State& state) {
  auto& f = fixture();
  solve::SparseCholesky cholesky;
  cholesky.factorize(f.newton[0]);
  std::size_t i = 0;
  for (auto _ : state) cholesky.factorize(f.newton[++i % 2]);
}

void solve_once(benchmark::State& state) {
  auto& f = fixture();
  solve::SparseCholesky cholesky;
  cholesky.factorize(f.newton[0]);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(f.newton[0].rows());
  Eigen::VectorXd x;
  for (auto _ : state) {
    cholesky.solve_in_place(b, x);
    benchmark::DoNotOptimize(x.data());
  }
}

// the first factorisation of a new solver: with its own analysis (two
// orderings tried from 2000 rows), or with the mass solver's taken
void first_factorization(benchmark::State& state) {
  auto& f = fixture();
  solve::SparseCholesky mass;
  mass.factorize(f.mass);
  const bool take = state.range(0) != 0;
  for (auto _ : state) {
    solve::SparseCholesky cholesky;
    if (take) cholesky.take_analysis(mass);
    cholesky.factorize(f.newton[0]);
  }
}

}  // namespace

BENCHMARK(refactorize)->Unit(benchmark::kMillisecond);
BENCHMARK(solve_once)->Unit(benchmark::kMicrosecond);
BENCHMARK(first_factorization)->ArgName("take")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
