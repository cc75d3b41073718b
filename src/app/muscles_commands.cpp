#include "app/muscles_commands.hpp"

#include <cmath>

#include "model/frame_clip.hpp"
#include "model/muscles_dynamics.hpp"
#include "model/muscles_equilibrium.hpp"
#include "scene/muscle_scene.hpp"
#include "util/errors.hpp"
#include "util/atomic_file.hpp"
#include "util/number_format.hpp"

namespace myofem::app {

namespace {

/// Names here are checked at load (no quotes or backslashes); paths may hold anything.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

void write_muscles_info(const std::string& scene_path, const scene::Scene& scene, const model::Model& model,
                        std::ostream& out) {
  int free_dofs = 0, tendons = 0;
  double mass = 0.0;
  for (const model::Model& m : model.muscles) {
    free_dofs += m.body->dofs().num_free();
    tendons += m.tendons.num_tendons();
    mass += m.body->total_mass();
  }
  out << "{\n"
      << "  \"scene\": " << quoted(scene_path) << ",\n"
      << "  \"nodes\": " << scene.mesh.num_nodes() << ",\n"
      << "  \"elements\": " << scene.mesh.num_elements() << ",\n"
      << "  \"dofs\": " << scene.mesh.num_dofs() << ",\n"
      << "  \"free_dofs\": " << free_dofs << ",\n"
      << "  \"fibers\": " << model::num_fibers(model) << ",\n"
      << "  \"tendons\": " << tendons << ",\n"
      << "  \"surfaces\": " << scene.surfaces.size() << ",\n"
      << "  \"colliders\": " << scene.colliders.size() << ",\n"
      << "  \"muscle_contact\": " << (scene.muscle_contact ? "true" : "false") << ",\n"
      << "  \"mass_g\": " << format_number(mass) << ",\n"
      << "  \"frames\": " << model::frame_clip(scene).size() << ",\n"
      << "  \"fps\": " << format_number(scene.render.fps) << ",\n"
      << "  \"muscles\": [";
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    const model::Model& m = model.muscles[i];
    const scene::MuscleEntry& entry = scene.muscles[i];
    out << (i ? "," : "") << "\n    {\"name\": " << quoted(entry.name) << ", \"nodes\": " << entry.mesh.num_nodes()
        << ", \"elements\": " << entry.mesh.num_elements() << ", \"free_dofs\": " << m.body->dofs().num_free()
        << ", \"fibers\": " << model::num_fibers(m) << ", \"tendons\": " << m.tendons.num_tendons()
        << ", \"material\": " << quoted(std::string(choice_name(entry.material_model)))
        << ", \"mass_g\": " << format_number(m.body->total_mass()) << "}";
  }
  out << "\n  ]";
  if (model.joint) out << ",\n  \"joint\": {\"name\": " << quoted(model.joint->name) << ", \"driven_by\": " << model.joint->insertions.size() << "}";
  out << "\n}\n";
}

void run_muscles_static(const scene::Scene& scene, const model::Model& model, const std::string& csv_path,
                        std::ostream& log) {
  const Eigen::VectorXd state = model::muscles_static_equilibrium(model);
  const model::MusclesDynamics dynamics(model);
  const Eigen::VectorXd u = dynamics.full(state);
  const auto& mesh = scene.mesh;
  int largest = 0;
  for (int n = 0; n < mesh.num_nodes(); ++n)
    if (u.segment<3>(3 * n).stableNorm() > u.segment<3>(3 * largest).stableNorm()) largest = n;
  std::vector<int> muscle_of(mesh.num_nodes(), 0);
  for (std::size_t i = 0; i < scene.muscles.size(); ++i)
    for (int n = 0; n < scene.muscles[i].mesh.num_nodes(); ++n) muscle_of[scene.muscles[i].first_node + n] = static_cast<int>(i);
  log << "static: " << scene.muscles.size() << " muscles, " << mesh.num_nodes() << " nodes, " << state.size()
      << " free dofs; largest displacement " << format_number(u.segment<3>(3 * largest).stableNorm()) << " cm at node "
      << mesh.node_ids[largest] << " of '" << scene.muscles[muscle_of[largest]].name << "'\n";
  if (dynamics.has_joint())
    log << "static: [joint] '" << model.joint->name << "' at " << format_number(dynamics.joint_angle(state) * 180.0 / M_PI)
        << " deg (held by the muscles)\n";
  if (dynamics.system().contact())
    log << "static: deepest point of a muscle inside another " << format_number(dynamics.penetration(state)) << " cm\n";
  if (csv_path.empty()) return;
  write_file_atomically(csv_path, [&](std::ostream& csv) {
    csv << "muscle,node,x,y,z,ux,uy,uz\n";
    for (int n = 0; n < mesh.num_nodes(); ++n) {
      csv << scene.muscles[muscle_of[n]].name << ',' << mesh.node_ids[n];
      for (int d = 0; d < 3; ++d) csv << ',' << format_number(mesh.nodes(n, d));
      for (int d = 0; d < 3; ++d) csv << ',' << format_number(u[3 * n + d]);
      csv << '\n';
    }
  });
}

scene::Scene experiment_scene(scene::Scene scene, const std::string& muscle, const std::string& experiment) {
  if (!scene.has_muscles()) {
    if (!muscle.empty()) throw InputError(scene.file, 0, "--muscle: the scene has one muscle ([mesh]); no name to give");
    return scene;
  }
  std::string known;
  for (const scene::MuscleEntry& m : scene.muscles) known += (known.empty() ? "" : ", ") + m.name;
  if (muscle.empty())
    throw InputError(scene.file, 0, experiment + " runs on one muscle: name it with --muscle (the scene's are " + known + ")");
  const int index = scene.find_muscle(muscle);
  if (index < 0) throw InputError(scene.file, 0, "--muscle: no muscle named '" + muscle + "' (the scene's are " + known + ")");
  return scene::muscle_scene(scene, index);
}

}  // namespace myofem::app
