#pragma once
/// @file commands.hpp
/// The `myofem` subcommands that need no GL: info, static, modes, simulate
/// and the paper's two experiments. Each takes one request (what the command
/// line said), opens with prepare_model, asks src/model for the result and
/// src/io to write it; files are written atomically. They throw InputError
/// or SolverError; main turns those into messages and exit codes.

#include <optional>
#include <ostream>
#include <string>

namespace myofem::app {

struct InfoRequest {
  std::string scene_path;
};

/// JSON summary of a scene: nodes, elements, dofs, free_dofs, fibers,
/// tendons, surfaces, colliders, material, mass, frames, fps [, joint].
void run_info(const InfoRequest& request, std::ostream& out);

struct StaticRequest {
  std::string scene_path;
  std::string csv_path;  ///< empty: none
};

/// The static equilibrium under the scene's loads, fibers at their t = 0
/// activation, tendons and contact (linear elastic alone: one Cholesky
/// solve; otherwise Newton with load stepping, then continuation); a dynamic
/// [joint]'s body hangs on the muscle. Reports on `log`; CSV
/// node,x,y,z,ux,uy,uz (input node ids, cm).
void run_static(const StaticRequest& request, std::ostream& log);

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
/// mode,frequency_hz[,natural_hz,damped_hz,damping_ratio][,muscle,muscle_share].
void run_modes(const ModesRequest& request, std::ostream& out);

struct SimulateRequest {
  std::string scene_path;
  std::string csv_path;            ///< empty: none
  std::string cache_path;          ///< empty: none (not both empty: the CLI requires one)
  std::string displacements_path;  ///< empty: none
  std::string nset;                ///< node set whose mean displacement the CSV gets; empty: none
  bool print_stats = false;        ///< CVODE's counters on the log
};

/// Dynamics without rendering. CSV: time_s, force_dyn, activation
/// [, elbow_angle_deg] [, ux, uy, uz (mean over node set `nset`, cm)]
/// [, penetration_cm], one row per [simulation] output_interval. With
/// `displacements_path`, a second CSV with every node's displacement at the
/// same times: time_s, then ux_<id>, uy_<id>, uz_<id> for each mesh node in
/// mesh order (ids of the input mesh; fixed nodes are zero), cm. On a
/// failure the rows so far are written, then the SolverError is rethrown.
/// With `cache_path`, also simulates the render clip's frames (1/fps apart)
/// and writes them as a trajectory cache (io/trajectory_cache.hpp), whole or
/// not at all.
void run_simulate(const SimulateRequest& request, std::ostream& log);

struct TensionLengthRequest {
  std::string scene_path;
  std::string csv_path;
  std::string plot_path;  ///< empty: none
  int num_lengths = 23;   ///< from 0.5 to 1.6 rest lengths, >= 2
  /// In a scene of several muscles the one it runs on, as a scene of its own
  /// (scene::muscle_scene); required there, refused in a scene of one.
  std::string muscle;
};

/// Tension-length experiment: CSV length_norm, fiber_length_passive_norm,
/// fiber_length_active_norm, passive_force_dyn, total_force_dyn, active_force_dyn.
void run_tension_length(const TensionLengthRequest& request, std::ostream& log);

struct QuickReleaseRequest {
  std::string scene_path;
  std::string csv_path;
  std::string plot_path;  ///< empty: none
  bool print_stats = false;
  std::string muscle;     ///< as TensionLengthRequest's
};

/// Quick-release experiment: CSV time_s, force_dyn, length_norm; a second CSV
/// <csv>_no_force_velocity.csv with f_V switched off; both in one plot.
void run_quick_release(const QuickReleaseRequest& request, std::ostream& log);

}  // namespace myofem::app
