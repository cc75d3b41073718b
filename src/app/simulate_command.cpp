// myofem simulate SCENE [--csv F] [--cache C] [--nset NAME] [--displacements U.csv] [--stats]

#include <optional>

#include "app/cache_match.hpp"
#include "app/commands.hpp"
#include "app/muscles_csv.hpp"
#include "app/prepare_model.hpp"
#include "app/reduction_stats.hpp"
#include "io/integrator_stats_line.hpp"
#include "io/simulation_output.hpp"
#include "io/trajectory_cache.hpp"
#include "model/clip_recording.hpp"
#include "model/dynamics.hpp"
#include "model/frame_clip.hpp"
#include "model/simulation_probe.hpp"
#include "util/errors.hpp"
#include "util/progress.hpp"

namespace myofem::app {

namespace {

/// The CSVs, one row per output interval; on a failure the rows so far, then the failure.
void write_outputs(const SimulateRequest& request, const scene::Scene& scene, const model::Model& model,
                   const std::vector<int>& set_nodes, std::ostream& log) {
  const model::Dynamics dynamics(model);
  if (dynamics.muscles()) {  // several muscles: their columns (muscles_csv.hpp)
    const solve::IntegratorStats stats =
        write_muscles_csv(scene, dynamics, set_nodes, request.csv_path, request.displacements_path);
    if (request.print_stats) {
      io::write_integrator_stats(stats, log);
      write_reduction_stats(dynamics, stats, log);
    }
    return;
  }
  const model::SimulationProbe probe(model, dynamics, set_nodes);
  io::CsvTable readings = io::probe_table(probe);
  std::optional<io::CsvTable> displacements;
  if (!request.displacements_path.empty()) displacements = io::nodal_displacement_table(scene.mesh);
  auto write = [&] {
    if (!request.csv_path.empty()) readings.write_file(request.csv_path);
    if (displacements) displacements->write_file(request.displacements_path);
  };
  try {
    const progress::Task task("simulate", scene.simulation.duration, "s", log);
    const solve::IntegratorStats stats = dynamics.integrate(
        scene.simulation.integrator, scene.simulation.duration, scene.simulation.output_interval,
        [&](double t, const Eigen::VectorXd& state, const Eigen::VectorXd& rate) {
          io::add_reading(readings, probe.read(t, state, rate));
          if (displacements) io::add_nodal_displacement(*displacements, t, probe.nodal_displacement(state));
        });
    if (request.print_stats) {
      io::write_integrator_stats(stats, log);
      write_reduction_stats(dynamics, stats, log);
    }
  } catch (const SolverError&) {
    write();
    throw;
  }
  write();
}

/// The render clip's frames as a trajectory cache (nothing on a failure: a
/// cache holds the whole clip or does not exist).
void write_cache(const SimulateRequest& request, const scene::Scene& scene, const model::Model& model,
                 std::ostream& log) {
  const model::Dynamics dynamics(model);
  io::TrajectoryCache cache;
  cache.header = clip_cache_header(scene, model::num_fibers(model));
  const model::FrameClip clip = model::frame_clip(scene);
  model::ClipRecording recording = [&] {
    const progress::Task task("simulate --cache", clip.times.back(), "s", log);
    return model::record_clip(dynamics, scene, clip);
  }();
  if (request.print_stats) {
    io::write_integrator_stats(recording.stats, log);
    write_reduction_stats(dynamics, recording.stats, log);
  }
  cache.frames = std::move(recording.frames);
  io::write_trajectory_cache(request.cache_path, cache);
  log << "wrote " << cache.frames.size() << " frames to " << request.cache_path << "\n";
}

}  // namespace

void run_simulate(const SimulateRequest& request, std::ostream& log) {
  std::vector<int> set_nodes;
  Opening opening;
  opening.scene_path = request.scene_path;
  opening.outputs = {request.csv_path, request.displacements_path, request.cache_path};
  opening.check_scene = [&](const scene::Scene& scene) {
    if (request.nset.empty()) return;
    const std::vector<int>* set = scene.mesh.find_node_set(request.nset);
    if (!set) throw InputError(request.scene_path, 0, "--nset: unknown node set '" + request.nset + "'");
    set_nodes = *set;
  };
  opening.model_until = through_duration;
  const Prepared prepared = prepare_model(opening);
  const model::Model& model = model_of(prepared);
  if (!request.csv_path.empty() || !request.displacements_path.empty())
    write_outputs(request, prepared.scene, model, set_nodes, log);
  if (!request.cache_path.empty()) write_cache(request, prepared.scene, model, log);
}

}  // namespace myofem::app
