// How muscle-on-muscle contact scales with the number of boundary faces: two
// k x k x 1 twenty-node slabs (4 x 4 x 0.5 cm each), the upper resting 0.01 cm
// into the lower across their whole 4 x 4 cm interface (so the points in
// contact grow with the faces, the worst case), every node jittered so that
// no two are aligned. Each benchmark evaluates one configuration: the forces
// (refit of both boundaries, broad phase, closest points), the tangents
// (the same plus the Hessians and the block writes), and the deepest
// penetration (refit and closest points, no forces).
// The counter faces is both bodies' boundary faces; faces_per_s should stay
// near constant (a log factor from the tree queries), and the fit to O(N)
// prints its RMS error. Not part of ctest.
// arm_*: the three muscles of scenes/arm_flexion.toml (their cages and
// embedded surfaces, 820 to 1,640 vertices each, as the scene builds them),
// the biceps moved back onto the brachialis by its gap at rest + 0.05 cm so
// that its points reach into the contact layer: what one evaluation costs
// in that scene.
//   build/tools/myofem_bench_muscle_contact [--benchmark_repetitions=3]

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>

#include "contact/muscle_contact.hpp"
#include "fem/box_mesh.hpp"
#include "fem/sparse_assembler.hpp"
#include "model/model.hpp"
#include "scene/scene.hpp"

namespace {

using namespace myofem;

struct Slabs {
  std::unique_ptr<contact::MuscleContact> contact;
  Eigen::VectorXd x, v;
  fem::SparseMatrix stiffness, damping;
  std::unique_ptr<fem::DofMap> dofs;
  int num_faces = 0;

  explicit Slabs(int k) {
    const fem::Mesh lower = fem::generate_box({4.0, 4.0, 0.5}, {k, k, 1}, {0.0, 0.0, 0.0});
    const fem::Mesh upper = fem::generate_box({4.0, 4.0, 0.5}, {k, k, 1}, {0.0, 0.0, 0.49});
    std::vector<contact::ContactBody> bodies;
    int first = 0;
    for (const fem::Mesh* mesh : {&lower, &upper}) {
      contact::ContactBody body;
      body.first_node = first;
      body.rest_positions = Eigen::Map<const Eigen::VectorXd>(mesh->nodes.data(), mesh->num_dofs());
      body.faces = fem::boundary_faces(*mesh);
      num_faces += static_cast<int>(body.faces.size());
      first += mesh->num_nodes();
      bodies.push_back(std::move(body));
    }
    x.resize(3 * first);
    x << bodies[0].rest_positions, bodies[1].rest_positions;
    std::mt19937 random(1);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < x.size(); ++i) x[i] += 1e-3 * unit(random);
    v = Eigen::VectorXd::Zero(x.size());
    contact = std::make_unique<contact::MuscleContact>(std::move(bodies), contact::PenaltyLaw{1e5, 0.02}, 10.0);
    // the tangents' pattern: the node pairs of each boundary face (a
    // target triangle's corners) and the pairs the contact couples
    dofs = std::make_unique<fem::DofMap>(first);
    std::vector<std::pair<int, int>> pairs = contact->coupled_node_pairs(x);
    for (const auto& body : contact->bodies())
      for (const auto& face : body.faces)
        for (int a : face)
          for (int b : face) pairs.emplace_back(body.first_node + a, body.first_node + b);
    std::vector<Eigen::Triplet<double>> entries;
    for (const auto& [a, b] : pairs)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          entries.emplace_back(3 * a + i, 3 * b + j, 0.0);
          entries.emplace_back(3 * b + i, 3 * a + j, 0.0);
        }
    stiffness.resize(x.size(), x.size());
    stiffness.setFromTriplets(entries.begin(), entries.end());
    damping = stiffness;
  }
};

Slabs& slabs(int k) {
  static std::map<int, std::unique_ptr<Slabs>> cache;
  auto& s = cache[k];
  if (!s) s = std::make_unique<Slabs>(k);
  return *s;
}

void report(benchmark::State& state, const Slabs& s) {
  state.counters["faces"] = s.num_faces;
  // faces handled per second of CPU: near constant for a near-linear cost
  state.counters["faces_per_s"] = benchmark::Counter(s.num_faces, benchmark::Counter::kIsIterationInvariantRate);
  state.SetComplexityN(s.num_faces);
}

struct Arm {
  std::unique_ptr<contact::MuscleContact> contact;
  Eigen::VectorXd x, v;
  fem::SparseMatrix stiffness, damping;
  std::unique_ptr<fem::DofMap> dofs;
  int num_faces = 0, num_vertices = 0;

  Arm() {
    // the scene's own contact: its cages (myofem cage, as the scene loads) and embedded surfaces
    const scene::Scene scene = scene::load_scene(std::string(MYOFEM_SOURCE_DIR) + "/scenes/arm_flexion.toml");
    const model::Model model = model::build_model(scene, 0.0);
    const contact::MuscleContact& rest = *model.muscle_contact;
    x = Eigen::Map<const Eigen::VectorXd>(scene.mesh.nodes.data(), scene.mesh.num_dofs());
    const double gap = rest.closest_approach(x, 10.0);
    const int first = rest.num_nodes();
    for (const contact::ContactBody& body : rest.bodies()) {
      num_faces += static_cast<int>(body.faces.size());
      for (const auto& surface : body.surfaces) num_vertices += static_cast<int>(surface->interpolation.rows());
      if (body.name == "biceps")
        for (int n = 0; n < body.rest_positions.size() / 3; ++n) x[3 * (body.first_node + n)] -= gap + 0.05;
    }
    v = Eigen::VectorXd::Zero(x.size());
    contact = std::make_unique<contact::MuscleContact>(rest.bodies(), contact::PenaltyLaw{1e6, 0.05}, 10.0);
    dofs = std::make_unique<fem::DofMap>(first);
    // a dense pattern: the arm's 228 nodes are few
    std::vector<Eigen::Triplet<double>> entries;
    for (int i = 0; i < x.size(); ++i)
      for (int j = 0; j < x.size(); ++j) entries.emplace_back(i, j, 0.0);
    stiffness.resize(x.size(), x.size());
    stiffness.setFromTriplets(entries.begin(), entries.end());
    damping = stiffness;
  }
};

Arm& arm() {
  static Arm a;
  return a;
}

void arm_report(benchmark::State& state, const Arm& a) {
  state.counters["faces"] = a.num_faces;
  state.counters["vertices"] = a.num_vertices;
  state.counters["pairs"] = static_cast<double>(a.contact->coupled_node_pairs(a.x).size());
}

void arm_forces(benchmark::State& state) {
  Arm& a = arm();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(a.x.size());
  for (auto _ : state) {
    a.contact->add_forces(a.x, a.v, f);
    benchmark::DoNotOptimize(f.data());
  }
  arm_report(state, a);
}

void arm_tangents(benchmark::State& state) {
  Arm& a = arm();
  fem::NodalBlockWriter kw(*a.dofs, a.stiffness), dw(*a.dofs, a.damping);
  for (auto _ : state) {
    a.contact->add_tangents(a.x, kw, dw);
    benchmark::DoNotOptimize(a.stiffness.valuePtr());
  }
  arm_report(state, a);
}

void forces(benchmark::State& state) {
  Slabs& s = slabs(static_cast<int>(state.range(0)));
  Eigen::VectorXd f = Eigen::VectorXd::Zero(s.x.size());
  for (auto _ : state) {
    s.contact->add_forces(s.x, s.v, f);
    benchmark::DoNotOptimize(f.data());
  }
  report(state, s);
}

void tangents(benchmark::State& state) {
  Slabs& s = slabs(static_cast<int>(state.range(0)));
  fem::NodalBlockWriter kw(*s.dofs, s.stiffness), dw(*s.dofs, s.damping);
  for (auto _ : state) {
    s.contact->add_tangents(s.x, kw, dw);
    benchmark::DoNotOptimize(s.stiffness.valuePtr());
  }
  report(state, s);
}

void penetration(benchmark::State& state) {
  Slabs& s = slabs(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(s.contact->deepest_penetration(s.x));
  report(state, s);
}

}  // namespace

BENCHMARK(forces)->RangeMultiplier(2)->Range(4, 64)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(tangents)->RangeMultiplier(2)->Range(4, 64)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(penetration)->RangeMultiplier(2)->Range(4, 64)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);

BENCHMARK(arm_forces)->Unit(benchmark::kMicrosecond);
BENCHMARK(arm_tangents)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
