// The reduced-dynamics speed targets of issue #17, in-process (no process
// start, no CSV): each scene's model build, reduced basis build (its
// equilibrium, eigen-solve, corrections and derivatives) and integration,
// median wall and CPU time over --repeats runs, beside the full model.
//
//   frog     scenes/frog_sag_reduced.toml, the 3 s clip (168 DOF);
//            target < 20 ms at a visual error <= 1.5e-3 (the error: with --error,
//            against the full model at rtol 1e-9, computed here)
//   refined  scenes/frog_sag_refined.toml with the same [reduction] and
//            tolerances, 1 simulated s (4,515 DOF); target < 0.2 s, basis included
//   box      the frog on 8 x 8 x 32 bricks (30,051 DOF), 1 simulated s;
//            target < 5 s, basis included
// Each reduced run at --rtol, --atol (default 1e-3, 1e-4: the shipped
// scene's) with [reduction] --reduction (default "modes = 30").
// The full model's figure beside: the whole clip for the frog, and for the
// larger meshes its first --full-duration s (default 0.02) scaled to one second.
//
//   build/tools/myofem_bench_reduced [--only frog,refined,box] [--repeats N] [--error] [--full-duration S]
//                                    [--rtol R] [--atol A] [--reduction "modes = 30\nmodal_derivatives = 8"]
//                                    [--set KEY=VALUE]... (more [simulation] keys of the reduced runs, e.g. max_order=2)
//   (--error with [reduction] cubature_tolerance: also the refined frog's and the box's error against the
//   exact projection on the same basis)
//   --basis-cache: instead of the medians and the full model, each reduced scene's first run (the basis built
//   and kept beside its scene, [reduction] basis_cache) against its rerun (the basis read), side by side, CPU and
//   wall. Without it every run builds its basis (basis_cache = false).

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "model/dynamics.hpp"
#include "model/model.hpp"
#include "scene/scene.hpp"
#include "util/errors.hpp"

namespace {

using namespace myofem;

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A scene file from a shipped one: [simulation] and [mesh] keys replaced, [reduction] replaced or dropped.
std::string variant(const std::string& shipped, const std::vector<std::pair<std::string, std::string>>& keys,
                    const std::string& reduction, const std::string& name) {
  std::string text = read_text(std::string(MYOFEM_SOURCE_DIR) + "/scenes/" + shipped);
  text = std::regex_replace(text, std::regex("\\.\\./assets/"), std::string(MYOFEM_SOURCE_DIR) + "/assets/");
  const auto at = text.find("\n[reduction]");
  if (at != std::string::npos) {
    const auto end = text.find("\n[", at + 1);
    text.erase(at, end == std::string::npos ? std::string::npos : end - at);
  }
  for (const auto& [key, value] : keys) {
    const std::regex line("\\n" + key + " = [^\\n]*");
    if (std::regex_search(text, line))
      text = std::regex_replace(text, line, "\n" + key + " = " + value);
    else
      text = std::regex_replace(text, std::regex("\\n\\[simulation\\]\\n"), "\n[simulation]\n" + key + " = " + value + "\n");
  }
  const std::string path = "/tmp/myofem_bench_reduced_" + std::to_string(::getpid()) + "_" + name + ".toml";
  std::ofstream(path) << text << "\n" << reduction;
  return path;
}

struct Timing {
  double build_wall = 0, build_cpu = 0;          // model and basis
  double integrate_wall = 0, integrate_cpu = 0;
  long steps = 0;
  model::ReductionSummary summary;
  std::vector<Eigen::VectorXd> outputs;          // full displacements
  double total_wall() const { return build_wall + integrate_wall; }
  double total_cpu() const { return build_cpu + integrate_cpu; }
};

Timing run(const std::string& path, bool keep_outputs) {
  Timing t;
  const scene::Scene scene = scene::load_scene(path);
  double wall = wall_now(), cpu = cpu_now();
  const model::Model model = model::build_model(scene, scene.simulation.duration);
  const model::Dynamics dynamics(model);
  t.build_wall = wall_now() - wall;
  t.build_cpu = cpu_now() - cpu;
  if (dynamics.reduced()) t.summary = dynamics.reduced()->summary();
  wall = wall_now();
  cpu = cpu_now();
  const auto stats = dynamics.integrate(scene.simulation.integrator, scene.simulation.duration,
                                        scene.simulation.output_interval,
                                        [&](double, const Eigen::VectorXd& u, const Eigen::VectorXd&) {
                                          if (keep_outputs)
                                            t.outputs.push_back(model.body->dofs().expand(dynamics.muscle_part(u)));
                                        });
  t.integrate_wall = wall_now() - wall;
  t.integrate_cpu = cpu_now() - cpu;
  t.steps = stats.steps;
  return t;
}

Timing median_of(const std::string& path, int repeats) {
  std::vector<Timing> runs;
  for (int k = 0; k < repeats; ++k) runs.push_back(run(path, false));
  std::sort(runs.begin(), runs.end(), [](const Timing& a, const Timing& b) { return a.total_wall() < b.total_wall(); });
  return runs[runs.size() / 2];
}

/// @param[out] at the output index where it is largest, if not null
double visual_error(const std::vector<Eigen::VectorXd>& run, const std::vector<Eigen::VectorXd>& reference,
                    double rest_length, std::size_t* at = nullptr) {
  double largest = 0.0;
  for (std::size_t k = 0; k < std::min(run.size(), reference.size()); ++k)
    for (Eigen::Index i = 0; i < run[k].size() / 3; ++i) {
      const double error = (run[k] - reference[k]).segment<3>(3 * i).norm();
      if (error > largest) {
        largest = error;
        if (at) *at = k;
      }
    }
  return largest / rest_length;
}

/// A kept basis' first run (built, kept) against its rerun (read), each model + basis and integration.
void report_rerun(const char* name, const std::string& path, double target) {
  const std::string kept = std::regex_replace(path, std::regex("\\.toml$"), ".basis");
  std::remove(kept.c_str());
  const Timing first = run(path, true), again = run(path, true);
  std::remove(kept.c_str());
  bool same = first.outputs.size() == again.outputs.size();
  for (std::size_t k = 0; same && k < first.outputs.size(); ++k)
    same = first.outputs[k].size() == again.outputs[k].size() &&
           std::memcmp(first.outputs[k].data(), again.outputs[k].data(), sizeof(double) * first.outputs[k].size()) == 0;
  const auto& s = first.summary;
  std::printf("%s: basis %d (%d modes, %d corrections, %d derivatives)%s\n", name, s.size, s.num_modes,
              s.num_corrections, s.num_derivatives, s.cubature ? ", with cubature" : "");
  for (const auto& [label, t] : {std::pair<const char*, const Timing*>{"first run (built, kept)", &first},
                                 {"rerun (read)", &again}})
    std::printf("  %-24s model + basis %.4f s CPU (%.4f wall%s), integration %.4f s CPU (%.4f wall), %ld steps; "
                "total %.4f s CPU (%.4f wall); target %.3g s: %s\n",
                label, t->build_cpu, t->build_wall,
                t->summary.read_from.empty() ? "" : (", read in " + std::to_string(t->summary.read_seconds) + " s").c_str(),
                t->integrate_cpu, t->integrate_wall, t->steps, t->total_cpu(), t->total_wall(), target,
                t->total_wall() < target ? "met" : "missed");
  std::printf("  rerun / first run: %.3g CPU, %.3g wall; outputs %s\n", again.total_cpu() / first.total_cpu(),
              again.total_wall() / first.total_wall(), same ? "identical, bit for bit" : "DIFFER");
}

void report(const char* name, const Timing& reduced, double target, const char* full_label, double full_wall,
            double full_cpu) {
  const auto& s = reduced.summary;
  std::printf("%s: basis %d (%d modes to %.1f Hz, %d corrections, %d derivatives)\n", name, s.size, s.num_modes,
              s.highest_mode_hz, s.num_corrections, s.num_derivatives);
  std::printf("  reduced: model + basis %.4f s wall (%.4f CPU; equilibrium %.4f, eigen-solve %.4f, corrections %.4f, "
              "derivatives %.4f), integration %.4f s wall (%.4f CPU), %ld steps, %.1f us per step\n",
              reduced.build_wall, reduced.build_cpu, s.equilibrium_seconds, s.eigen_seconds, s.corrections_seconds,
              s.derivatives_seconds, reduced.integrate_wall, reduced.integrate_cpu, reduced.steps,
              1e6 * reduced.integrate_wall / std::max(1L, reduced.steps));
  if (s.cubature)
    std::printf("  cubature: %d of %d elements kept (and %d tendons exact; %d rows of the basis), fit to %.3g on %d "
                "samples in %.4f s (in the build)\n",
                s.cubature_kept, s.cubature_candidates, s.cubature_exact, s.cubature_rows, s.cubature_error,
                s.cubature_samples, s.cubature_seconds);
  std::printf("  total %.4f s wall (%.4f CPU); integration alone %.4f s; target %.3g s: %s (%.1fx)\n",
              reduced.total_wall(), reduced.total_cpu(), reduced.integrate_wall, target,
              reduced.total_wall() < target ? "met" : "missed", reduced.total_wall() / target);
  std::printf("  full model: %s %.3f s wall (%.3f CPU); reduced / full: %.3g wall, %.3g CPU\n", full_label, full_wall,
              full_cpu, reduced.total_wall() / full_wall, reduced.total_cpu() / full_cpu);
}

}  // namespace

int main(int argc, char** argv) {
  std::string only = "frog,refined,box";
  int repeats = 3;
  bool with_error = false, keep_basis = false;
  double full_duration = 0.02;
  std::string rtol = "1e-3", atol = "1e-4", reduction_keys = "modes = 30";  // scenes/frog_sag_reduced.toml's
  std::vector<std::pair<std::string, std::string>> extra;  // --set: more [simulation] keys of the reduced runs
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--only" && i + 1 < argc) only = argv[++i];
    else if (a == "--repeats" && i + 1 < argc) repeats = std::max(1, std::atoi(argv[++i]));
    else if (a == "--error") with_error = true;
    else if (a == "--basis-cache") keep_basis = true;
    else if (a == "--full-duration" && i + 1 < argc) full_duration = std::atof(argv[++i]);
    else if (a == "--rtol" && i + 1 < argc) rtol = argv[++i];
    else if (a == "--atol" && i + 1 < argc) atol = argv[++i];
    else if (a == "--reduction" && i + 1 < argc) reduction_keys = argv[++i];
    else if (a == "--set" && i + 1 < argc) {
      const std::string setting = argv[++i];
      const auto equals = setting.find('=');
      if (equals == std::string::npos) {
        std::fprintf(stderr, "error: --set %s: expected KEY=VALUE\n", setting.c_str());
        return 2;
      }
      extra.emplace_back(setting.substr(0, equals), setting.substr(equals + 1));
    }
    else {
      std::fprintf(stderr, "usage: %s [--only frog,refined,box] [--repeats N] [--error] [--full-duration S] "
                   "[--rtol R] [--atol A] [--reduction KEYS] [--set KEY=VALUE]... [--basis-cache]\n", argv[0]);
      return 2;
    }
  }
  try {
    std::string keys_text = std::regex_replace(reduction_keys, std::regex("\\\\n"), "\n");
    const std::string reduced_keys = "[reduction]\n" + keys_text + "\n" + (keep_basis ? "" : "basis_cache = false\n");
    std::printf("reduced: rtol %s, atol %s, [reduction] %s\n", rtol.c_str(), atol.c_str(),
                std::regex_replace(keys_text, std::regex("\n"), "; ").c_str());
    std::vector<std::pair<std::string, std::string>> loose = {{"rtol", rtol}, {"atol", atol}};
    for (const auto& [key, value] : extra) {
      loose.emplace_back(key, value);
      std::printf("reduced: [simulation] %s = %s\n", key.c_str(), value.c_str());
    }
    if (only.find("frog") != std::string::npos) {
      const std::string reduced = variant("frog_sag_reduced.toml", loose, reduced_keys, "frog");
      if (keep_basis) {
        report_rerun("frog (168 DOF, 3 s)", reduced, 0.020);
      } else {
        const std::string full = variant("frog_sag.toml", {}, "", "frog_full");
        const Timing r = median_of(reduced, repeats), f = median_of(full, repeats);
        report("frog (168 DOF, 3 s)", r, 0.020, "the clip (scenes/frog_sag.toml, rtol 1e-5)", f.total_wall(),
               f.total_cpu());
        if (with_error) {
          const std::string reference = variant("frog_sag.toml", {{"rtol", "1e-9"}, {"atol", "1e-10"}}, "", "frog_ref");
          const Timing ref = run(reference, true), again = run(reduced, true), full_again = run(full, true);
          std::printf("  visual error (largest nodal error / 6 cm) against the full model at rtol 1e-9: reduced %.2e, "
                      "the full model at its rtol 1e-5 %.2e\n",
                      visual_error(again.outputs, ref.outputs, 6.0), visual_error(full_again.outputs, ref.outputs, 6.0));
        }
      }
    }
    for (const auto& [label, divisions] : {std::pair<std::string, std::string>{"refined", "[4, 4, 16]"},
                                           {"box", "[8, 8, 32]"}}) {
      if (only.find(label) == std::string::npos) continue;
      auto keys = loose;
      keys.emplace_back("duration", "1.0");
      keys.emplace_back("divisions", divisions);
      const std::string reduced = variant("frog_sag.toml", keys, reduced_keys, label);
      if (keep_basis) {
        report_rerun(label == "refined" ? "refined frog (4,515 DOF, 1 s)" : "box 8x8x32 (30,051 DOF, 1 s)", reduced,
                     label == "refined" ? 0.2 : 5.0);
        continue;
      }
      const std::string full =
          variant("frog_sag.toml", {{"duration", std::to_string(full_duration)}, {"divisions", divisions}}, "", label + "_full");
      const Timing r = median_of(reduced, label == "box" ? 1 : repeats);
      const Timing f = run(full, false);
      const std::string full_label = "rtol 1e-5, its first " + std::to_string(full_duration) + " s took " +
                                     std::to_string(f.total_wall()) + " s wall (" + std::to_string(f.steps) +
                                     " steps); per simulated s";
      report(label == "refined" ? "refined frog (4,515 DOF, 1 s)" : "box 8x8x32 (30,051 DOF, 1 s)", r,
             label == "refined" ? 0.2 : 5.0, full_label.c_str(), f.total_wall() / full_duration,
             f.total_cpu() / full_duration);
      if (with_error && r.summary.cubature) {
        // what the cubature adds to the basis' error: against the exact projection on the same basis
        const std::string exact_keys =
            std::regex_replace(reduced_keys, std::regex("\ncubature_tolerance = [^\n]*"), "");
        const std::string exact = variant("frog_sag.toml", keys, exact_keys, label + "_exact");
        const Timing with = run(reduced, true), without = run(exact, true);
        std::size_t at = 0;
        const double error = visual_error(with.outputs, without.outputs, 6.0, &at);
        std::printf("  the cubature's visual error (largest nodal difference / 6 cm) against the exact projection "
                    "on the same basis: %.2e at output %zu (exact projection: integration %.4f s wall, %ld steps)\n",
                    error, at, without.integrate_wall, without.steps);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
