// myofem: offline renderer of muscle deformation movies from a finite element
// model of skeletal muscle (after Chen & Zeltzer 1992). This file is only the
// command-line wiring; see DESIGN.md for the contract.
//
// Exit codes: 0 success, 2 bad input (`error: <file>[:<line>]: <what>`),
// 1 a computation that failed (singular system, divergence).

#include <CLI/CLI.hpp>

#include <iostream>
#include <new>

#include "app/cage_command.hpp"
#include "app/commands.hpp"
#include "app/export_command.hpp"
#include "app/huge_page_relaunch.hpp"
#include "app/render_command.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

int main(int argc, char** argv) {
  myofem::app::remember_command_line(argv);
  CLI::App app{"myofem: finite element muscle simulation and rendering"};
  app.require_subcommand(1);
  // an empty name is a mistake (an unset shell variable), not "no file"
  const CLI::Validator non_empty(
      [](std::string& text) { return text.empty() ? std::string("must not be empty") : std::string(); }, "");

  myofem::app::InfoRequest info_request;
  auto* info = app.add_subcommand("info", "JSON summary of a scene");
  info->add_option("scene", info_request.scene_path, "scene file (.toml)")->required()->check(non_empty);

  myofem::app::StaticRequest static_request;
  auto* statics = app.add_subcommand("static", "equilibrium displacements as CSV");
  statics->add_option("scene", static_request.scene_path, "scene file (.toml)")->required()->check(non_empty);
  statics->add_option("--csv", static_request.csv_path, "output CSV: node,x,y,z,ux,uy,uz")->check(non_empty);

  myofem::app::ModesRequest modes_request;
  auto* modes = app.add_subcommand("modes", "natural frequencies (and damping) of the model linearised about its static equilibrium");
  modes->add_option("scene", modes_request.scene_path, "scene file (.toml)")->required()->check(non_empty);
  modes->add_option("--count", modes_request.count, "number of modes (default 10)")->check(CLI::Range(1, 100000));
  modes->add_option("--csv", modes_request.csv_path, "output CSV: mode,frequency_hz[,natural_hz,damped_hz,damping_ratio][,muscle,muscle_share]")->check(non_empty);
  modes->add_option("--activation", modes_request.activation, "fiber activation of the equilibrium (default: the scene's at t = 0)")
      ->check(CLI::Range(0.0, 1.0));
  modes->add_flag("--damped", modes_request.damped, "also solve (lambda^2 M + lambda D + K) phi = 0: natural and damped frequency, damping ratio");
  modes->add_flag("--spectrum", modes_request.spectrum, "also the damped spectrum by decade of |lambda| (count, damping ratios)");
  modes->add_option("--time", modes_request.time, "linearise about the simulated state at this time, s (not the static equilibrium)")
      ->check(CLI::PositiveNumber);
  modes->add_flag("--elastic", modes_request.elastic_only, "the elastic body alone at rest (no fibers, tendons, contact)");

  auto* experiment = app.add_subcommand("experiment", "the paper's validation experiments");
  experiment->require_subcommand(1);
  myofem::app::TensionLengthRequest tension_length_request;
  auto* tension_length = experiment->add_subcommand("tension-length", "isometric force against length (Fig. 13)");
  tension_length->add_option("scene", tension_length_request.scene_path, "scene file (.toml)")->required()->check(non_empty);
  tension_length->add_option("--csv", tension_length_request.csv_path, "output CSV")->required()->check(non_empty);
  tension_length->add_option("--plot", tension_length_request.plot_path, "output plot (PNG)")->check(non_empty);
  tension_length->add_option("--muscle", tension_length_request.muscle, "in a scene of several muscles, the one to run on")
      ->check(non_empty);
  tension_length->add_option("--lengths", tension_length_request.num_lengths, "number of lengths from 0.5 to 1.6")
      ->check(CLI::Range(2, 1000));

  myofem::app::QuickReleaseRequest quick_release_request;
  auto* quick_release = experiment->add_subcommand("quick-release", "force after a quick release (Fig. 14)");
  quick_release->add_option("scene", quick_release_request.scene_path, "scene file (.toml)")->required()->check(non_empty);
  quick_release->add_option("--csv", quick_release_request.csv_path, "output CSV")->required()->check(non_empty);
  quick_release->add_option("--plot", quick_release_request.plot_path, "output plot (PNG)")->check(non_empty);
  quick_release->add_flag("--stats", quick_release_request.print_stats, "print CVODE's counters");
  quick_release->add_option("--muscle", quick_release_request.muscle, "in a scene of several muscles, the one to run on")
      ->check(non_empty);

  myofem::app::SimulateRequest simulate_request;
  auto* simulate = app.add_subcommand("simulate", "dynamics without rendering, as CSV and/or a trajectory cache");
  simulate->add_option("scene", simulate_request.scene_path, "scene file (.toml)")->required()->check(non_empty);
  auto* simulate_csv = simulate->add_option("--csv", simulate_request.csv_path, "output CSV: time_s,force_dyn,activation[,ux,uy,uz]")->check(non_empty);
  auto* simulate_cache = simulate->add_option("--cache", simulate_request.cache_path, "output trajectory cache of the render clip's frames")->check(non_empty);
  simulate->callback([simulate_csv, simulate_cache] {
    if (simulate_csv->count() == 0 && simulate_cache->count() == 0)
      throw CLI::ValidationError("simulate: needs --csv F or --cache F (or both)");
  });
  simulate->add_option("--nset", simulate_request.nset, "node set whose mean displacement is written")->check(non_empty);
  simulate->add_option("--displacements", simulate_request.displacements_path,
                       "also write every node's displacement per row: time_s,ux_<id>,uy_<id>,uz_<id>,... (cm)")->check(non_empty);
  simulate->add_flag("--stats", simulate_request.print_stats, "print CVODE's counters");

  myofem::app::RenderRequest render_request;
  auto* render = app.add_subcommand("render", "render the clip to PNG frames (and a movie)");
  render->add_option("scene", render_request.scene_path, "scene file (.toml)")->required()->check(non_empty);
  render->add_option("-o,--output", render_request.output_dir, "output directory for frame_NNNN.png")->check(non_empty);
  render->add_option("--frames", render_request.frames, "frames A:B (B exclusive), default all")->check(non_empty);
  render->add_option("--size", render_request.size, "image size WxH, default the scene's")->check(non_empty);
  render->add_option("--movie", render_request.movie, "also encode an H.264 movie (needs ffmpeg)")->check(non_empty);
  render->add_flag("--stats", render_request.print_stats, "print CVODE's counters");
  render->add_option("--from-cache", render_request.from_cache, "draw the states of this trajectory cache (no simulation)")->check(non_empty);
  render->add_option("--color-by", render_request.color_by,
                     "field on the muscle: none, activation, fiber_stretch, fiber_force, von_mises, displacement")
      ->check(non_empty);
  render->add_option("--contact-sheet", render_request.contact_sheet, "also (or only) one PNG of every Nth frame with its time")
      ->check(non_empty);
  render->add_option("--every", render_request.every, "the contact sheet's frame step N (default 1)");

  myofem::app::ExportRequest export_request;
  auto* exporter = app.add_subcommand("export", "a cached clip as OBJ + PC2/MDD point caches and a ParaView series");
  exporter->add_option("scene", export_request.scene_path, "scene file (.toml)")->required()->check(non_empty);
  exporter->add_option("--from-cache", export_request.from_cache, "trajectory cache (myofem simulate --cache)")->required()->check(non_empty);
  auto* export_obj = exporter->add_option("--obj", export_request.obj, "rest surfaces as OBJ (one object, a group per surface)")->check(non_empty);
  auto* export_pc2 = exporter->add_option("--pc2", export_request.pc2, "surface vertices per frame, PC2 point cache")->check(non_empty);
  auto* export_mdd = exporter->add_option("--mdd", export_request.mdd, "surface vertices per frame, MDD point cache")->check(non_empty);
  auto* export_vtu = exporter->add_option("--vtu", export_request.vtu_dir, "directory for a ParaView .pvd of .vtu frames")->check(non_empty);
  exporter->callback([=] {
    if (export_obj->count() + export_pc2->count() + export_mdd->count() + export_vtu->count() == 0)
      throw CLI::ValidationError("export: needs at least one of --obj, --pc2, --mdd, --vtu");
  });

  myofem::app::CageRequest cage_request;
  auto* cage = app.add_subcommand("cage", "a C3D20 cage around a muscle surface: DIR/cage.inp, DIR/scene.toml, a JSON report");
  cage->add_option("surface", cage_request.surface, "the muscle's surface (OBJ, STL, PLY, glTF/GLB, FBX, ...)")->required()->check(non_empty);
  cage->add_option("-o,--output", cage_request.output_dir, "output directory for cage.inp and scene.toml")->required()->check(non_empty);
  cage->add_option("--unit", cage_request.unit, "the surface's length unit: mm, cm (default) or m")->check(CLI::IsMember({"mm", "cm", "m"}));
  cage->add_option("--bricks", cage_request.bricks, "bricks AxBxC: across the width, across the thickness, along (default: from the shape)")->check(non_empty);
  cage->add_option("--fiber-direction", cage_request.fiber_direction, "x,y,z: fibers along this world direction (a pennate muscle)")->check(non_empty);
  cage->add_option("--attach", cage_request.attach, "BONE[:DIST]: a node set of the nodes within DIST cm of this bone, tied to it in the scene (repeatable)")
      ->check(non_empty)
      ->expected(1)
      ->allow_extra_args(false)  // one bone per --attach: a surface after it stays the surface
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);

  // --profile on every command: where the time went, on stderr after the run
  bool profile = false;
  for (auto* command : {info, statics, modes, tension_length, quick_release, simulate, render, exporter, cage})
    command->add_flag("--profile", profile, "print where the time went (sections, counts, seconds) on stderr");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }

  myofem::profile::set_enabled(profile);
  if (myofem::app::relaunched_with_huge_pages()) myofem::profile::add_count("process.relaunched_with_huge_pages", 1);
  // prints the profile however the command ends
  struct ProfileReport {
    bool on;
    ~ProfileReport() {
      if (on) myofem::profile::report(std::cerr);
    }
  } report{profile};
  try {
    MYOFEM_PROFILE_SCOPE("command");
    if (*info) myofem::app::run_info(info_request, std::cout);
    if (*statics) myofem::app::run_static(static_request, std::cerr);
    if (*modes) myofem::app::run_modes(modes_request, std::cout);
    if (*tension_length) myofem::app::run_tension_length(tension_length_request, std::cerr);
    if (*quick_release) myofem::app::run_quick_release(quick_release_request, std::cerr);
    if (*simulate) myofem::app::run_simulate(simulate_request, std::cerr);
    if (*render) myofem::app::run_render(render_request, std::cerr);
    if (*exporter) myofem::app::run_export(export_request, std::cerr);
    if (*cage) myofem::app::run_cage(cage_request, std::cout, std::cerr);
    // info's JSON, modes' table: output like any other (`> /dev/full` is a failure)
    if (!std::cout.flush()) throw myofem::InputError("standard output", 0, "write failed");
  } catch (const myofem::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const myofem::SolverError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory (the model or the clip is too large for this machine)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
