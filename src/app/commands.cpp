#include "app/commands.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "scene/model.hpp"
#include "scene/scene.hpp"
#include "solve/tension_length.hpp"
#include "solve/linear_static.hpp"
#include "solve/modal_analysis.hpp"
#include "util/atomic_file.hpp"
#include "util/errors.hpp"

namespace myofem::app {

namespace {

fem::ElasticBody make_body(const scene::Scene& scene) {
  return fem::ElasticBody(scene.mesh, scene.material, scene.fixed_dofs());
}

std::string format_number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  return buffer;
}

/// Draws a plot with tools/plot_experiment.py (matplotlib); the CSV stays the source of truth.
void plot(const std::string& kind, const std::string& csv_path, const std::string& plot_path, std::ostream& log) {
  if (plot_path.empty()) return;
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string script = std::string(MYOFEM_SOURCE_DIR) + "/tools/plot_experiment.py";
  const std::string command = python + " '" + script + "' " + kind + " '" + csv_path + "' '" + plot_path + "'";
  if (std::system(command.c_str()) != 0) throw InputError(plot_path, 0, "plotting failed (needs python3-matplotlib)");
  log << "wrote " << plot_path << "\n";
}

}  // namespace

void run_info(const std::string& scene_path, std::ostream& out) {
  const scene::Scene scene = scene::load_scene(scene_path);
  const fem::ElasticBody body = make_body(scene);
  out << "{\n"
      << "  \"scene\": \"" << scene_path << "\",\n"
      << "  \"nodes\": " << scene.mesh.num_nodes() << ",\n"
      << "  \"elements\": " << scene.mesh.num_elements() << ",\n"
      << "  \"dofs\": " << scene.mesh.num_dofs() << ",\n"
      << "  \"free_dofs\": " << body.dofs().num_free() << ",\n"
      << "  \"fibers\": 0,\n"
      << "  \"tendons\": 0,\n"
      << "  \"surfaces\": 0,\n"
      << "  \"material\": \"" << scene.material_model << "\",\n"
      << "  \"mass_g\": " << format_number(body.total_mass()) << "\n"
      << "}\n";
}

void run_static(const std::string& scene_path, const std::string& csv_path, std::ostream& log) {
  const scene::Scene scene = scene::load_scene(scene_path);
  const fem::ElasticBody body = make_body(scene);
  const Eigen::VectorXd load = body.body_force(scene.gravity) + body.dofs().restrict(scene.nodal_force());
  const Eigen::VectorXd u =
      solve::solve_linear_static(body, load, Eigen::VectorXd::Zero(body.dofs().num_full()));

  const auto& mesh = scene.mesh;
  int largest = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n)
    if (u.segment<3>(3 * n).norm() > u.segment<3>(3 * largest).norm()) largest = n;
  log << "static: " << mesh.num_nodes() << " nodes, " << body.dofs().num_free()
      << " free dofs; largest displacement " << format_number(u.segment<3>(3 * largest).norm())
      << " cm at node " << mesh.node_ids[largest] << "\n";

  if (csv_path.empty()) return;
  write_file_atomically(csv_path, [&](std::ostream& csv) {
    csv << "node,x,y,z,ux,uy,uz\n";
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      csv << mesh.node_ids[n];
      for (int d = 0; d < 3; ++d) csv << ',' << format_number(mesh.nodes(n, d));
      for (int d = 0; d < 3; ++d) csv << ',' << format_number(u[3 * n + d]);
      csv << '\n';
    }
  });
}

void run_modes(const std::string& scene_path, int count, const std::string& csv_path, std::ostream& out) {
  const scene::Scene scene = scene::load_scene(scene_path);
  const fem::ElasticBody body = make_body(scene);
  const Eigen::VectorXd hz = solve::lowest_modes(body, count).frequencies_hz();
  out << "mode frequency_hz\n";
  for (int i = 0; i < hz.size(); ++i) out << i + 1 << ' ' << format_number(hz[i]) << '\n';
  if (csv_path.empty()) return;
  write_file_atomically(csv_path, [&](std::ostream& csv) {
    csv << "mode,frequency_hz\n";
    for (int i = 0; i < hz.size(); ++i) csv << i + 1 << ',' << format_number(hz[i]) << '\n';
  });
}

void run_tension_length(const std::string& scene_path, const std::string& csv_path, const std::string& plot_path,
                        int num_lengths, std::ostream& log) {
  const scene::Scene scene = scene::load_scene(scene_path);
  if (!scene.muscle) throw InputError(scene_path, 0, "tension-length needs a [muscle] table");
  if (scene.tendons.size() < 2) throw InputError(scene_path, 0, "tension-length needs two [[tendon]] groups (bone and clamp)");
  const scene::Model model = scene::build_model(scene, 0.0);
  std::vector<double> lengths;
  for (int i = 0; i < num_lengths; ++i) lengths.push_back(0.5 + 1.1 * i / (num_lengths - 1));
  lengths.push_back(1.0);
  const auto points = solve::run_tension_length(model.system(), model.measured_tendon, lengths, model.max_isometric_force);
  log << "length_norm  fiber_passive  fiber_active  passive_dyn  total_dyn  active_dyn\n";
  for (const auto& p : points) {
    char line[200];
    std::snprintf(line, sizeof line, "%8.4f %12.4f %13.4f %12.5g %10.5g %11.5g\n", p.length_norm,
                  p.fiber_length_passive_norm, p.fiber_length_active_norm, p.passive_force, p.total_force, p.active_force);
    log << line;
  }
  write_file_atomically(csv_path, [&](std::ostream& csv) {
    csv << "length_norm,fiber_length_passive_norm,fiber_length_active_norm,passive_force_dyn,total_force_dyn,active_force_dyn\n";
    for (const auto& p : points)
      csv << format_number(p.length_norm) << ',' << format_number(p.fiber_length_passive_norm) << ','
          << format_number(p.fiber_length_active_norm) << ',' << format_number(p.passive_force) << ','
          << format_number(p.total_force) << ',' << format_number(p.active_force) << '\n';
  });
  plot("tension-length", csv_path, plot_path, log);
}

}  // namespace myofem::app
