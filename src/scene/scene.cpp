#include "scene/scene.hpp"

#include <algorithm>
#include <filesystem>

#include "scene/movie_keys.hpp"
#include "scene/table_readers.hpp"
#include "util/profiler.hpp"

namespace myofem::scene {

namespace {

namespace fs = std::filesystem;

/// Reads the table [key], when present, with `read`; then rejects its unread keys.
template <class Read>
void read_table(TableReader& top, const std::string& key, Read read) {
  if (const toml::table* item = top.subtable(key)) {
    TableReader table(*item, top.file(), "[" + key + "]");
    read(table);
    table.finish();
  }
}

/// The same for each table of the array [[key]].
template <class Read>
void read_tables(TableReader& top, const std::string& key, Read read) {
  for (const toml::table* item : top.table_array(key)) {
    TableReader table(*item, top.file(), "[[" + key + "]]");
    read(table);
    table.finish();
  }
}

}  // namespace

std::vector<int> Scene::fixed_dofs() const { return scene::fixed_dofs(fixed); }

std::vector<int> fixed_dofs(const std::vector<FixedSet>& sets) {
  std::vector<int> dofs;
  for (const auto& set : sets)
    for (int node : set.nodes)
      for (int d = 0; d < 3; ++d) dofs.push_back(3 * node + d);
  std::sort(dofs.begin(), dofs.end());
  dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
  return dofs;
}

Eigen::VectorXd Scene::nodal_force() const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(mesh.num_dofs());
  for (const auto& load : nodal_loads)
    for (int node : load.nodes) f.segment<3>(3 * node) += load.force;
  return f;
}

Scene load_scene(const std::string& path) {
  MYOFEM_PROFILE_SCOPE("scene.load");
  if (!fs::exists(path)) throw InputError(path, 0, "cannot open scene file");
  if (fs::is_directory(path)) throw InputError(path, 0, "is a directory, not a scene file");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path, static_cast<int>(e.source().begin.line), std::string(e.description()));
  }
  Scene scene;
  scene.file = path;
  TableReader top(root, path, "scene");
  const fs::path scene_dir = fs::path(path).parent_path();

  // mesh first: every node set below refers to it
  const auto require = [&](const char* key) {
    if (!root.contains(key)) throw InputError(path, 0, std::string("missing table [") + key + "]");
  };
  require("mesh");
  read_table(top, "mesh", [&](TableReader& t) { scene.mesh = read_mesh(t, scene_dir); });
  require("material");
  read_table(top, "material", [&](TableReader& t) { read_material(t, scene.material_model, scene.material); });
  read_table(top, "gravity", [&](TableReader& t) { scene.gravity = read_gravity(t); });
  read_tables(top, "fixed", [&](TableReader& t) { scene.fixed.push_back(read_fixed(t, scene.mesh)); });
  read_tables(top, "nodal_load", [&](TableReader& t) { scene.nodal_loads.push_back(read_nodal_load(t, scene.mesh)); });
  read_table(top, "damping", [&](TableReader& t) { scene.damping = read_damping(t); });
  read_table(top, "simulation", [&](TableReader& t) { scene.simulation = read_simulation(t); });

  read_table(top, "muscle", [&](TableReader& t) { scene.muscle = read_muscle(t, scene.mesh); });
  const double muscle_force = scene.muscle ? scene.muscle->max_isometric_force : 0.0;
  read_tables(top, "tendon", [&](TableReader& t) {
    scene.tendons.push_back(read_tendon(t, scene.mesh, muscle_force));
    if (scene.tendons.back().measure) {
      if (scene.measured_tendon >= 0) t.fail("measure", "only one [[tendon]] group may be measured");
      scene.measured_tendon = static_cast<int>(scene.tendons.size()) - 1;
    }
  });
  // without an explicit choice, the last group (the clamp, by convention) is measured
  if (scene.measured_tendon < 0 && !scene.tendons.empty()) scene.measured_tendon = static_cast<int>(scene.tendons.size()) - 1;
  read_table(top, "quick_release",
             [&](TableReader& t) { scene.quick_release = read_quick_release(t, scene.simulation.duration); });

  // the joint before the surfaces riding on it, the surfaces before the colliders naming them
  read_table(top, "joint",
             [&](TableReader& t) { scene.joint = read_joint(t, scene.mesh, scene.muscle ? &*scene.muscle : nullptr); });
  read_tables(top, "surface", [&](TableReader& t) { scene.surfaces.push_back(read_surface(t, scene_dir, scene)); });
  read_tables(top, "collider", [&](TableReader& t) { scene.colliders.push_back(read_collider(t, scene, scene_dir)); });

  read_table(top, "camera", [&](TableReader& t) {
    scene.camera = read_camera(t);
    scene.camera.motion = read_camera_motion(t);
  });
  scene.camera_keys = read_camera_keys(top, top.file());
  read_tables(top, "light", [&](TableReader& t) { scene.lights.push_back(read_light(t)); });
  read_table(top, "render", [&](TableReader& t) {
    scene.render = read_render(t);
    scene.render.field = read_field(t);
    scene.render.overlay = read_overlay(t, scene.mesh);
    scene.render.shading = read_shading(t);
  });

  read_table(top, "reduction", [&](TableReader& t) {
    scene.reduction = read_reduction(t, scene.simulation.integrator.linear_solver);
  });

  top.finish();
  return scene;
}

}  // namespace myofem::scene
