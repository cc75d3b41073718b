// Micro-benchmarks of one 1280x720 frame of scenes/frog_sag.toml (the pulled-
// taut state at t = 2.5 s): assembling the frame (surface deformation,
// normals, arrows), drawing it with OSMesa, and encoding its PNG with the
// chosen settings against the alternatives. Not part of ctest.
//   build/tools/myofem_bench_frame [--benchmark_repetitions=5]

#include <benchmark/benchmark.h>

#include "app/frame_assembly.hpp"
#include "model/model.hpp"
#include "model/muscle_trajectory.hpp"
#include "model/trajectory_sample.hpp"
#include "render/png_writer.hpp"
#include "render/renderer.hpp"

namespace {

using namespace myofem;

struct Fixture {
  scene::Scene scene = scene::load_scene(std::string(MYOFEM_SOURCE_DIR) + "/scenes/frog_sag.toml");
  model::Model model = model::build_model(scene, scene.simulation.duration);
  model::TrajectorySample sample;
  Fixture() {
    const model::MuscleSystem system = model.system();
    model::integrate_trajectory(system, scene.simulation.integrator, 2.5, 2.5,
                                [&](double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
                                  sample = model::sample_state(system, t, u, v);
                                });
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void assemble(benchmark::State& state) {
  auto& f = fixture();
  const app::FrameAssembly assembly(f.scene);
  for (auto _ : state) benchmark::DoNotOptimize(assembly.frame(f.sample));
}

void draw(benchmark::State& state) {
  auto& f = fixture();
  const app::FrameAssembly assembly(f.scene);
  const render::Frame frame = assembly.frame(f.sample);
  render::Renderer renderer(1280, 720, std::string(MYOFEM_SOURCE_DIR) + "/shaders", 4);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(frame));
}

void encode(benchmark::State& state) {
  auto& f = fixture();
  const app::FrameAssembly assembly(f.scene);
  render::Renderer renderer(1280, 720, std::string(MYOFEM_SOURCE_DIR) + "/shaders", 4);
  const render::RgbImage image = renderer.render(assembly.frame(f.sample));
  render::PngOptions options;
  options.compression_level = static_cast<int>(state.range(0));
  options.filter = static_cast<render::PngFilter>(state.range(1));
  std::size_t bytes = 0;
  for (auto _ : state) bytes = render::encode_png(image, options).size();
  state.counters["bytes"] = static_cast<double>(bytes);
}

BENCHMARK(assemble)->Unit(benchmark::kMillisecond);
BENCHMARK(draw)->Unit(benchmark::kMillisecond);
// compression level x filter (0 none, 1 sub, 2 up, 3 paeth, 4 all)
BENCHMARK(encode)->Unit(benchmark::kMillisecond)->ArgsProduct({{1, 2, 6}, {0, 1, 4}});

}  // namespace

BENCHMARK_MAIN();
