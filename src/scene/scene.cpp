#include "scene/scene.hpp"

#include <algorithm>
#include <filesystem>

#include "scene/movie_keys.hpp"
#include "scene/table_readers.hpp"
#include "util/input_file.hpp"
#include "util/number_format.hpp"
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

int Scene::find_muscle(const std::string& name) const {
  for (std::size_t i = 0; i < muscles.size(); ++i)
    if (muscles[i].name == name) return static_cast<int>(i);
  return -1;
}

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
  if (const std::string why = not_a_regular_file(path); !why.empty()) throw InputError(path, 0, why);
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
  if (root.contains("muscles")) {
    // several muscles, each with its own mesh, material and fibers; the scene's mesh is their union
    for (const char* key : {"mesh", "material", "muscle"})
      if (const toml::node* node = root.get(key))
        throw InputError(path, static_cast<int>(node->source().begin.line),
                         std::string("[") + key + "]: a scene of [[muscles]] gives each muscle its own [muscles." +
                             (std::string(key) == "muscle" ? "fibers" : key) + "]");
    read_tables(top, "muscles", [&](TableReader& t) { scene.muscles.push_back(read_muscle_entry(t, scene_dir, scene)); });
    if (scene.muscles.empty()) throw InputError(path, 0, "[[muscles]]: must be an array of tables, one per muscle");
    scene.mesh = union_of_muscles(scene.muscles);
    scene.mesh.source_file = path;
    scene.material_model = scene.muscles.front().material_model;
    scene.material = scene.muscles.front().material;
  } else {
    require("mesh");
    read_table(top, "mesh", [&](TableReader& t) { scene.mesh = read_mesh(t, scene_dir); });
    require("material");
    read_table(top, "material", [&](TableReader& t) { read_material(t, scene.material_model, scene.material); });
  }
  read_table(top, "gravity", [&](TableReader& t) { scene.gravity = read_gravity(t); });
  read_tables(top, "fixed", [&](TableReader& t) { scene.fixed.push_back(read_fixed(t, scene)); });
  read_tables(top, "nodal_load", [&](TableReader& t) { scene.nodal_loads.push_back(read_nodal_load(t, scene)); });
  read_table(top, "damping", [&](TableReader& t) { scene.damping = read_damping(t); });
  read_table(top, "simulation", [&](TableReader& t) { scene.simulation = read_simulation(t); });

  if (!scene.has_muscles()) read_table(top, "muscle", [&](TableReader& t) { scene.muscle = read_muscle(t, scene.mesh); });
  read_tables(top, "tendon", [&](TableReader& t) {
    scene.tendons.push_back(read_tendon(t, scene));
    if (scene.tendons.back().measure) {
      // one measured group per muscle (its force_dyn)
      for (std::size_t i = 0; i + 1 < scene.tendons.size(); ++i)
        if (scene.tendons[i].measure && scene.tendons[i].muscle == scene.tendons.back().muscle)
          t.fail("measure", scene.has_muscles() ? "only one [[tendon]] group of a muscle may be measured"
                                                : "only one [[tendon]] group may be measured");
      if (scene.measured_tendon < 0) scene.measured_tendon = static_cast<int>(scene.tendons.size()) - 1;
    }
  });
  // without an explicit choice, the last group (the clamp, by convention) is measured
  if (scene.measured_tendon < 0 && !scene.tendons.empty()) scene.measured_tendon = static_cast<int>(scene.tendons.size()) - 1;
  read_table(top, "quick_release",
             [&](TableReader& t) { scene.quick_release = read_quick_release(t, scene.simulation.duration); });

  // the joint before the surfaces riding on it, the surfaces before the colliders naming them
  read_table(top, "joint", [&](TableReader& t) { scene.joint = read_joint(t, scene); });
  read_tables(top, "surface", [&](TableReader& t) { scene.surfaces.push_back(read_surface(t, scene_dir, scene)); });
  read_tables(top, "collider", [&](TableReader& t) { scene.colliders.push_back(read_collider(t, scene, scene_dir)); });
  read_table(top, "muscle_contact", [&](TableReader& t) {
    if (!scene.has_muscles()) t.fail("stiffness", "contact between muscles needs several, named in [[muscles]]");
    scene.muscle_contact = read_muscle_contact(t);
  });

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
    // the cubature weighs one muscle's elements, on its own linear split
    if (scene.has_muscles() && scene.reduction->cubature_tolerance)
      t.fail("cubature_tolerance", "is not supported in a scene of several muscles ([[muscles]])");
    // a kept basis is keyed by one muscle's model: several muscles build theirs each run
    if (scene.has_muscles()) {
      if (t.has("basis_cache") && !(t.is_boolean("basis_cache") && !t.boolean("basis_cache", true)))
        t.fail("basis_cache", "is not supported in a scene of several muscles ([[muscles]]): the basis is built each run");
      scene.reduction->basis_cache.clear();
    }
    // a training run past the clip's end would learn motion the clip never shows
    if (scene.reduction->training_duration && *scene.reduction->training_duration > scene.simulation.duration)
      t.fail("training_duration", "is longer than the clip: [simulation] duration is " +
                                      format_number(scene.simulation.duration) + " s");
  });

  top.finish();
  return scene;
}

}  // namespace myofem::scene
