#pragma once
/// @file commands.hpp
/// The `myofem` subcommands. Each reads its scene, does the least work its
/// output needs, and writes its files atomically. They throw InputError or
/// SolverError; main turns those into messages and exit codes.

#include <optional>
#include <ostream>
#include <string>

namespace myofem::app {

/// JSON summary of a scene: nodes, elements, dofs, free_dofs, fibers, tendons, surfaces.
void run_info(const std::string& scene_path, std::ostream& out);

/// Linear elastic equilibrium; CSV node,x,y,z,ux,uy,uz (input node ids, cm).
void run_static(const std::string& scene_path, const std::string& csv_path, std::ostream& log);

struct ModesRequest {
  std::string scene_path;
  int count = 10;
  std::string csv_path;                ///< empty: none
  std::optional<double> activation;    ///< fibers' activation; default the scene's at t = 0
  bool damped = false;                 ///< also the damped problem's frequencies and damping ratios
  bool spectrum = false;               ///< also the damped spectrum by decade (implies the damped solve)
  bool elastic_only = false;           ///< the elastic body alone, at rest (the old `modes`)
  /// Linearise about the state `simulate` reaches at this time, s (with its
  /// velocity and activation) instead of the static equilibrium.
  std::optional<double> time;
};

/// Lowest `count` natural frequencies of the model `simulate` integrates,
/// linearised about the static equilibrium (`static`'s, at the activation
/// asked for) or about the simulated state at a time: printed (with `# ` comment lines), and as CSV
/// mode,frequency_hz[,natural_hz,damped_hz,damping_ratio].
void run_modes(const ModesRequest& request, std::ostream& out);

/// Tension-length experiment: CSV length_norm, fiber_length_passive_norm,
/// fiber_length_active_norm, passive_force_dyn, total_force_dyn, active_force_dyn.
/// In a scene of several muscles `muscle` names the one it runs on (as a
/// scene of its own: scene::muscle_scene); required there, refused elsewhere.
void run_tension_length(const std::string& scene_path, const std::string& csv_path, const std::string& plot_path,
                        int num_lengths, std::ostream& log, const std::string& muscle = "");

/// Dynamics without rendering: CSV time_s, force_dyn, activation [, ux, uy, uz
/// (mean over node set `nset`, cm)], one row per [simulation] output_interval.
/// With `displacements_path`, a second CSV with every node's displacement at
/// the same times: time_s, then ux_<id>, uy_<id>, uz_<id> for each mesh node
/// in mesh order (ids of the input mesh; fixed nodes are zero), cm.
/// On a failure the rows so far are written, then the SolverError is rethrown.
/// With `cache_path`, also simulates the render clip's frames (1/fps apart)
/// and writes them as a trajectory cache (io/trajectory_cache.hpp), whole or
/// not at all. Either path may be empty (not both: the CLI requires one).
/// With `displacements_path`, also every node's displacement at each output
/// row: time_s, ux_<id>, uy_<id>, uz_<id>, ... (cm).
void run_simulate(const std::string& scene_path, const std::string& csv_path, const std::string& nset,
                  const std::string& cache_path, bool print_stats, std::ostream& log,
                  const std::string& displacements_path = "");

/// Quick-release experiment: CSV time_s, force_dyn, length_norm; a second CSV
/// <csv>_no_force_velocity.csv with f_V switched off; both in one plot.
/// `muscle` as for run_tension_length.
void run_quick_release(const std::string& scene_path, const std::string& csv_path, const std::string& plot_path,
                       bool print_stats, std::ostream& log, const std::string& muscle = "");

}  // namespace myofem::app
