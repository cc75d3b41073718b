// The cost of simulating several muscles together against each alone:
// scenes/arm_flexion.toml (brachialis, biceps over it, triceps, the dynamic
// elbow they drive, contact between them) for its first `duration` seconds,
// and each of its muscles as a scene of its own (scene::muscle_scene: no
// joint, no contact, its insertion end free) for the same time. Reports CPU
// seconds per simulated second (the counter cpu_per_simulated_s) and CVODE's
// steps; compare "arm" with the sum of the "alone/<muscle>" lines of one run.
// Not part of ctest.
//   build/tools/myofem_bench_arm_muscles [--benchmark_repetitions=3]

#include <benchmark/benchmark.h>

#include <ctime>

#include "model/model.hpp"
#include "model/muscle_trajectory.hpp"
#include "model/muscles_dynamics.hpp"
#include "scene/muscle_scene.hpp"
#include "scene/scene.hpp"

namespace {

using namespace myofem;

constexpr double duration = 0.6;  // s: the flexors switch on at 0.3 s

scene::Scene arm() {
  scene::Scene s = scene::load_scene(std::string(MYOFEM_SOURCE_DIR) + "/scenes/arm_flexion.toml");
  s.simulation.duration = duration;
  return s;
}

void report(benchmark::State& state, long steps, std::clock_t start) {
  state.counters["steps"] = static_cast<double>(steps);
  const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;  // this process: one thread here
  state.counters["cpu_per_simulated_s"] = cpu / static_cast<double>(state.iterations()) / duration;
  state.counters["cpu_per_step_ms"] = 1e3 * cpu / static_cast<double>(state.iterations()) / static_cast<double>(steps);
}

void BM_Arm(benchmark::State& state) {
  const scene::Scene scene = arm();
  long steps = 0;
  const std::clock_t start = std::clock();
  for (auto _ : state) {
    const model::Model model = model::build_model(scene, duration);
    const model::MusclesDynamics dynamics(model);
    steps = dynamics
                .integrate(scene.simulation.integrator, duration, scene.simulation.output_interval,
                           [](double, const Eigen::VectorXd&, const Eigen::VectorXd&) {})
                .steps;
  }
  report(state, steps, start);
}

void BM_Alone(benchmark::State& state) {
  const scene::Scene scene = scene::muscle_scene(arm(), static_cast<int>(state.range(0)));
  state.SetLabel(arm().muscles[state.range(0)].name);
  long steps = 0;
  const std::clock_t start = std::clock();
  for (auto _ : state) {
    const model::Model model = model::build_model(scene, duration);
    const model::MuscleSystem system = model.system();
    steps = model::integrate_trajectory(system, scene.simulation.integrator, duration, scene.simulation.output_interval,
                                        [](double, const Eigen::VectorXd&, const Eigen::VectorXd&) {})
                .steps;
  }
  report(state, steps, start);
}

}  // namespace

BENCHMARK(BM_Arm)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Alone)->DenseRange(0, 2)->Unit(benchmark::kSecond)->Iterations(1);

BENCHMARK_MAIN();
