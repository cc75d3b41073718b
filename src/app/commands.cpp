#include "app/commands.hpp"

#include <cstdio>

#include "scene/scene.hpp"
#include "solve/linear_static.hpp"
#include "solve/modal_analysis.hpp"
#include "util/atomic_file.hpp"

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

}  // namespace myofem::app
