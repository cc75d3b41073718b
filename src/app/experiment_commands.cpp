// myofem experiment tension-length | quick-release SCENE --csv F [--plot P.png]: the paper's validation.

#include "app/commands.hpp"
#include "app/experiment_plot.hpp"
#include "app/muscles_commands.hpp"
#include "app/prepare_model.hpp"
#include "io/experiment_output.hpp"
#include "io/integrator_stats_line.hpp"
#include "model/quick_release.hpp"
#include "model/rigid_restraints.hpp"
#include "model/tension_length.hpp"
#include "util/errors.hpp"
#include "util/progress.hpp"

namespace myofem::app {

namespace {

/// `csv_path` with `suffix` before its .csv (or at its end): the companion curve's file.
std::string companion_path(const std::string& csv_path, const std::string& suffix) {
  std::string stem = csv_path;
  if (stem.size() > 4 && stem.substr(stem.size() - 4) == ".csv") stem.resize(stem.size() - 4);
  return stem + suffix + ".csv";
}

}  // namespace

void run_tension_length(const TensionLengthRequest& request, std::ostream& log) {
  Opening opening;
  opening.scene_path = request.scene_path;
  opening.outputs = {request.csv_path, request.plot_path};
  opening.check_scene = [&](scene::Scene& scene) { scene = experiment_scene(std::move(scene), request.muscle, "tension-length"); };
  opening.needs_muscle_and_tendons = "tension-length";
  opening.model_until = at_start;
  const Prepared prepared = prepare_model(opening);
  const model::Model& model = model_of(prepared);
  model::require_held(prepared.scene, model);
  const std::vector<double> lengths = model::tension_length_series(request.num_lengths);
  const auto points = [&] {
    const progress::Task task("tension-length", static_cast<double>(lengths.size()), "lengths", log);
    return model::run_tension_length(model.system(), model.measured_tendon, lengths, model.max_isometric_force);
  }();
  io::write_tension_length_log(points, log);
  io::tension_length_table(points).write_file(request.csv_path);
  plot_experiment("tension-length", {request.csv_path}, request.plot_path, log);
}

void run_quick_release(const QuickReleaseRequest& request, std::ostream& log) {
  Opening opening;
  opening.scene_path = request.scene_path;
  opening.outputs = {request.csv_path, request.plot_path};
  opening.check_scene = [&](scene::Scene& scene) {
    scene = experiment_scene(std::move(scene), request.muscle, "quick-release");
    // the paper's experiment is the full model's; tension-length's equilibria are the same either way
    if (scene.reduction)
      throw InputError(scene.reduction->file, scene.reduction->line,
                       "[reduction]: experiment quick-release integrates the full model, not a reduced one "
                       "(reduced dynamics is for simulate and render): remove the table to run it");
  };
  opening.needs_muscle_and_tendons = "quick-release";
  opening.model_until = through_duration;
  const Prepared prepared = prepare_model(opening);
  const scene::Scene& scene = prepared.scene;
  const model::Model& model = model_of(prepared);
  const model::QuickReleaseProtocol protocol = model::quick_release_protocol(scene);

  auto run = [&](const model::MuscleSystem& system, const std::string& path, const char* label) {
    solve::IntegratorStats stats;
    const auto samples = [&] {
      const progress::Task task(std::string("quick-release, ") + label, protocol.duration, "s", log);
      return model::run_quick_release(system, model.measured_tendon, protocol, scene.simulation.integrator, &stats);
    }();
    if (request.print_stats) {
      log << label << ": ";
      io::write_integrator_stats(stats, log);
    }
    io::quick_release_table(samples).write_file(path);
    log << "wrote " << path << "\n";
  };
  run(model.system(), request.csv_path, "with force-velocity");
  // the same without force-velocity, for comparison (the paper's plucked string)
  const std::string no_fv_path = companion_path(request.csv_path, "_no_force_velocity");
  run(model::without_force_velocity(model), no_fv_path, "without force-velocity");
  plot_experiment("quick-release", {request.csv_path, no_fv_path}, request.plot_path, log);
}

}  // namespace myofem::app
