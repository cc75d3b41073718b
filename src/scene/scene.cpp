#include "scene/scene.hpp"

#include <algorithm>
#include <filesystem>

#include "fem/box_mesh.hpp"
#include "fem/inp_reader.hpp"
#include "scene/table_reader.hpp"

namespace myofem::scene {

namespace {

namespace fs = std::filesystem;

fem::Mesh read_mesh(TableReader& table, const fs::path& scene_dir) {
  if (table.has("file")) {
    const std::string name = table.required_string("file");
    const fs::path path = fs::path(name).is_absolute() ? fs::path(name) : scene_dir / name;
    if (!fs::exists(path)) table.fail("file", "mesh file '" + path.string() + "' does not exist");
    fem::Mesh mesh = fem::read_inp(path.string());
    mesh.source_file = path.string();
    return mesh;
  }
  const std::string generator = table.string("generator", "");
  if (generator.empty()) table.fail("file", "missing: give a mesh file or generator = \"box\"");
  if (generator != "box") table.fail("generator", "unknown generator '" + generator + "' (known: box)");
  const Eigen::Vector3d size = table.required_vector3("size");
  if ((size.array() <= 0.0).any()) table.fail("size", "every edge length must be > 0");
  const Eigen::Vector3d divisions = table.required_vector3("divisions");
  for (int d = 0; d < 3; ++d)
    if (divisions[d] < 1 || divisions[d] != std::floor(divisions[d]) || divisions[d] > 1000)
      table.fail("divisions", "must be three whole numbers from 1 to 1000");
  const Eigen::Vector3d origin = table.vector3("origin", Eigen::Vector3d::Zero());
  fem::Mesh mesh = fem::generate_box(size, divisions.cast<int>(), origin);
  mesh.source_file = table.file();
  return mesh;
}

std::vector<int> node_set(const fem::Mesh& mesh, TableReader& table) {
  std::string name = table.required_string("nset");
  std::string upper = name;
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
  const auto it = mesh.node_sets.find(upper);
  if (it == mesh.node_sets.end()) table.fail("nset", "unknown node set '" + name + "'");
  return it->second;
}

void read_material(TableReader& table, Scene& scene) {
  scene.material_model = table.string("model", "linear");
  if (scene.material_model == "corotational" || scene.material_model == "neo_hookean")
    table.fail("model", "'" + scene.material_model + "' is not implemented yet (available: linear)");
  if (scene.material_model != "linear")
    table.fail("model", "unknown material model '" + scene.material_model + "' (known: linear)");
  scene.material.youngs_modulus = table.positive_number("youngs_modulus");
  scene.material.poisson_ratio = table.required_number("poisson_ratio");
  if (!(scene.material.poisson_ratio < 0.5) || !(scene.material.poisson_ratio > -1.0))
    table.fail("poisson_ratio", "must lie in (-1, 0.5)");
  scene.material.density = table.positive_number("density");
}

}  // namespace

std::vector<int> Scene::fixed_dofs() const {
  std::vector<int> dofs;
  for (const auto& set : fixed)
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
  if (!fs::exists(path)) throw InputError(path, 0, "cannot open scene file");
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
  const toml::table* mesh_table = top.subtable("mesh");
  if (!mesh_table) throw InputError(path, 0, "missing table [mesh]");
  {
    TableReader table(*mesh_table, path, "[mesh]");
    scene.mesh = read_mesh(table, scene_dir);
    table.finish();
  }

  const toml::table* material_table = top.subtable("material");
  if (!material_table) throw InputError(path, 0, "missing table [material]");
  {
    TableReader table(*material_table, path, "[material]");
    read_material(table, scene);
    table.finish();
  }

  if (const auto* gravity_table = top.subtable("gravity")) {
    TableReader table(*gravity_table, path, "[gravity]");
    scene.gravity = table.required_vector3("acceleration");
    table.finish();
  }

  for (const auto* item : top.table_array("fixed")) {
    TableReader table(*item, path, "[[fixed]]");
    FixedSet set;
    set.nset = table.required_string("nset");
    set.nodes = node_set(scene.mesh, table);
    table.finish();
    scene.fixed.push_back(std::move(set));
  }

  for (const auto* item : top.table_array("nodal_load")) {
    TableReader table(*item, path, "[[nodal_load]]");
    NodalLoad load;
    load.nset = table.required_string("nset");
    load.nodes = node_set(scene.mesh, table);
    load.force = table.required_vector3("force");
    table.finish();
    scene.nodal_loads.push_back(std::move(load));
  }

  if (const auto* damping_table = top.subtable("damping")) {
    TableReader table(*damping_table, path, "[damping]");
    scene.damping.mass = table.number("mass", 0.0);
    scene.damping.stiffness = table.number("stiffness", 0.0);
    if (scene.damping.mass < 0.0) table.fail("mass", "must be >= 0");
    if (scene.damping.stiffness < 0.0) table.fail("stiffness", "must be >= 0");
    table.finish();
  }

  if (const auto* simulation_table = top.subtable("simulation")) {
    TableReader table(*simulation_table, path, "[simulation]");
    auto& sim = scene.simulation;
    sim.duration = table.positive_number("duration", sim.duration);
    sim.output_interval = table.positive_number("output_interval", sim.output_interval);
    sim.rtol = table.positive_number("rtol", sim.rtol);
    sim.atol = table.positive_number("atol", sim.atol);
    sim.max_step = table.number("max_step", sim.max_step);
    if (sim.max_step < 0.0) table.fail("max_step", "must be >= 0");
    table.finish();
  }

  top.finish();
  return scene;
}

}  // namespace myofem::scene
