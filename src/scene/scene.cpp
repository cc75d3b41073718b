#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <Eigen/Geometry>

#include "contact/capsule_distance.hpp"
#include "contact/ellipsoid_distance.hpp"
#include "contact/mesh_distance.hpp"
#include "contact/placement.hpp"
#include "contact/plane_distance.hpp"
#include "contact/sphere_distance.hpp"
#include "embed/surface_mesh.hpp"
#include "fem/box_mesh.hpp"
#include "fem/inp_reader.hpp"
#include "scene/table_reader.hpp"
#include "util/fnv1a.hpp"
#include "util/input_file.hpp"
#include "util/profiler.hpp"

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
  // about 2.5 million DOF, whose matrices and factor take several GB: a
  // larger box would fail (or be killed) for want of memory
  constexpr double max_bricks = 2e5;
  if (divisions.prod() > max_bricks)
    table.fail("divisions", std::to_string(static_cast<long long>(divisions.prod())) +
                                " bricks in all; at most 200000");
  const Eigen::Vector3d origin = table.vector3("origin", Eigen::Vector3d::Zero());
  fem::Mesh mesh = fem::generate_box(size, divisions.cast<int>(), origin);
  mesh.source_file = table.file();
  return mesh;
}

std::vector<int> node_set(const fem::Mesh& mesh, TableReader& table) {
  const std::string name = table.required_string("nset");
  const std::vector<int>* set = mesh.find_node_set(name);
  if (!set) table.fail("nset", "unknown node set '" + name + "'");
  // a set of only dropped nodes (no element uses them) ends up here too
  if (set->empty()) table.fail("nset", "node set '" + name + "' has no node of an element");
  return *set;
}

void read_material(TableReader& table, Scene& scene) {
  scene.material_model = table.string("model", "linear");
  if (scene.material_model != "linear" && scene.material_model != "corotational" && scene.material_model != "neo_hookean")
    table.fail("model", "unknown material model '" + scene.material_model + "' (known: linear, corotational, neo_hookean)");
  scene.material.youngs_modulus = table.positive_number("youngs_modulus");
  scene.material.poisson_ratio = table.required_number("poisson_ratio");
  if (!(scene.material.poisson_ratio < 0.5) || !(scene.material.poisson_ratio > -1.0))
    table.fail("poisson_ratio", "must lie in (-1, 0.5)");
  scene.material.density = table.positive_number("density");
}

std::vector<int> element_set(const fem::Mesh& mesh, TableReader& table, const std::string& key) {
  if (!table.has(key)) {
    std::vector<int> all(mesh.num_elements());
    for (int e = 0; e < mesh.num_elements(); ++e) all[e] = e;
    return all;
  }
  const std::string name = table.required_string(key);
  const std::vector<int>* set = mesh.find_element_set(name);
  if (!set) table.fail(key, "unknown element set '" + name + "'");
  return *set;
}

/// [[t, v1, v2, ...]] knots with increasing t and `width` values each.
std::vector<std::vector<double>> knot_table(TableReader& table, const toml::table& raw, const std::string& key,
                                            std::size_t width) {
  const auto* array = raw.get(key)->as_array();
  if (!array || array->empty()) table.fail(key, "must be an array of [time, ...] knots");
  std::vector<std::vector<double>> rows;
  for (const auto& item : *array) {
    const auto* row = item.as_array();
    if (!row || row->size() != width + 1) table.fail(key, "each knot must be [time_s, " + std::to_string(width) + " value(s)]");
    std::vector<double> values;
    for (const auto& v : *row) {
      const auto number = v.value<double>();
      if (!number || !std::isfinite(*number)) table.fail(key, "knots must hold numbers");
      values.push_back(*number);
    }
    if (!rows.empty() && !(values[0] > rows.back()[0])) table.fail(key, "knot times must increase");
    rows.push_back(values);
  }
  table.number_array_used(key);
  return rows;
}

MuscleSpec read_muscle(TableReader& table, const toml::table& raw, const fem::Mesh& mesh) {
  MuscleSpec m;
  m.max_isometric_force = table.positive_number("max_isometric_force");
  m.elements = element_set(mesh, table, "elements");
  if (table.is_array("fiber_direction")) {
    m.fiber_axis = table.required_vector3("fiber_direction");
    if (m.fiber_axis->norm() < 1e-12) table.fail("fiber_direction", "must not be zero");
  } else {
    const std::string direction = table.string("fiber_direction", "zeta");
    if (direction == "xi") m.fiber_direction = 0;
    else if (direction == "eta") m.fiber_direction = 1;
    else if (direction == "zeta") m.fiber_direction = 2;
    else
      table.fail("fiber_direction", "must be \"xi\", \"eta\" or \"zeta\" (the elements' natural direction) or a "
                                    "world direction [x, y, z]");
  }
  if (table.has("fiber_length")) m.fiber_length = table.positive_number("fiber_length");
  const std::string split = table.string("fiber_force_split", "series");
  if (split == "series") m.force_split = muscle::ForceSplit::series;
  else if (split == "cross_section") m.force_split = muscle::ForceSplit::cross_section;
  else if (split == "paper") m.force_split = muscle::ForceSplit::paper;
  else table.fail("fiber_force_split", "must be \"series\", \"cross_section\" or \"paper\"");
  m.max_shortening_velocity = table.positive_number("max_shortening_velocity", m.max_shortening_velocity);
  const double pennation_deg = table.number("pennation_deg", 0.0);
  if (pennation_deg < 0.0 || pennation_deg >= 90.0) table.fail("pennation_deg", "must lie in [0, 90)");
  m.pennation = pennation_deg * M_PI / 180.0;
  m.force_velocity = table.boolean("force_velocity", true);
  if (table.has("activation")) {
    m.activation_times.clear();
    m.activation_values.clear();
    for (const auto& knot : knot_table(table, raw, "activation", 1)) {
      if (knot[1] < 0.0 || knot[1] > 1.0) table.fail("activation", "activation values must lie in [0, 1]");
      m.activation_times.push_back(knot[0]);
      m.activation_values.push_back(knot[1]);
    }
  }
  m.activation_dynamics = table.boolean("activation_dynamics", false);
  m.activation_time = table.positive_number("activation_time", m.activation_time);
  m.deactivation_time = table.positive_number("deactivation_time", m.deactivation_time);
  return m;
}

TendonSpec read_tendon(TableReader& table, const toml::table& raw, const fem::Mesh& mesh, double default_force) {
  TendonSpec t;
  t.name = table.string("name", "");
  t.nodes = node_set(mesh, table);
  if (t.name.empty()) t.name = table.required_string("nset");
  t.direction = table.required_vector3("direction");
  if (t.direction.norm() < 1e-12) table.fail("direction", "must not be zero");
  t.direction.normalize();
  t.rest_length = table.positive_number("rest_length");
  t.slack = table.number("slack", 0.0);
  if (!(std::abs(t.slack) < t.rest_length)) table.fail("slack", "must lie in (-rest_length, rest_length)");
  t.max_force = table.positive_number("max_force", default_force);
  if (!(t.max_force > 0.0)) table.fail("max_force", "missing: give max_force or a [muscle] max_isometric_force");
  if (table.has("motion")) {
    t.motion_times.clear();
    t.motion_offsets.clear();
    for (const auto& knot : knot_table(table, raw, "motion", 3)) {
      t.motion_times.push_back(knot[0]);
      t.motion_offsets.emplace_back(knot[1], knot[2], knot[3]);
    }
  }
  t.measure = table.boolean("measure", false);
  t.damping_ratio = table.number("damping_ratio", t.damping_ratio);
  if (!(t.damping_ratio >= 0.0)) table.fail("damping_ratio", "must be >= 0");
  return t;
}

double radians(double degrees) { return degrees * M_PI / 180.0; }

JointSpec read_joint(TableReader& table, const fem::Mesh& mesh, const MuscleSpec* muscle) {
  JointSpec j;
  j.name = table.string("name", j.name);
  if (j.name.empty()) table.fail("name", "must not be empty");
  const std::string coupling = table.string("coupling", "kinematic");
  if (coupling != "kinematic" && coupling != "dynamic") table.fail("coupling", "must be \"kinematic\" or \"dynamic\"");
  j.dynamic = coupling == "dynamic";
  j.hinge = table.required_vector3("hinge");
  j.axis = table.required_vector3("axis");
  if (j.axis.norm() < 1e-12) table.fail("axis", "must not be zero");
  j.axis.normalize();
  j.insertion = table.required_vector3("insertion");
  const Eigen::Vector3d arm = j.insertion - j.hinge;
  if ((arm - j.axis.dot(arm) * j.axis).norm() < 1e-6) table.fail("insertion", "must not lie on the hinge axis");
  j.nset = table.required_string("nset");
  j.nodes = node_set(mesh, table);
  j.rest_angle = radians(table.number("rest_angle_deg", 0.0));
  if (table.has("limits_deg")) {
    const std::vector<double> limits = table.number_array("limits_deg");
    if (limits.size() != 2 || !(limits[0] < limits[1]) || limits[1] - limits[0] > 360.0)
      table.fail("limits_deg", "must be [min, max] with min < max, at most 360 degrees apart");
    j.min_angle = radians(limits[0]);
    j.max_angle = radians(limits[1]);
  }
  j.initial_angle = radians(table.number("initial_angle_deg", j.rest_angle * 180.0 / M_PI));
  if (j.initial_angle < j.min_angle || j.initial_angle > j.max_angle)
    table.fail("initial_angle_deg", "must lie within limits_deg");

  // the body's dynamics (read in both modes, so one key switches a scene)
  j.mass = table.number("mass", 0.0);
  if (j.mass < 0.0) table.fail("mass", "must be >= 0");
  j.hand = table.vector3("hand", j.insertion);
  j.center_of_mass = table.vector3("center_of_mass", 0.5 * (j.hinge + j.hand));
  j.inertia = table.number("inertia", 0.0);
  if (j.inertia < 0.0) table.fail("inertia", "must be >= 0 (0: a uniform rod from the hinge to the hand)");
  j.hand_mass = table.number("hand_mass", 0.0);
  if (j.hand_mass < 0.0) table.fail("hand_mass", "must be >= 0");
  j.damping = table.number("damping", 0.0);
  if (j.damping < 0.0) table.fail("damping", "must be >= 0");
  j.limit_stiffness = table.number("limit_stiffness", j.limit_stiffness);
  if (j.limit_stiffness < 0.0) table.fail("limit_stiffness", "must be >= 0");
  j.tendon_rest_length = table.number("tendon_rest_length", 0.0);
  if (j.tendon_rest_length < 0.0) table.fail("tendon_rest_length", "must be > 0 (or 0: each node's rest distance)");
  j.tendon_max_force = table.number("tendon_max_force", muscle ? muscle->max_isometric_force : 0.0);
  if (j.tendon_max_force < 0.0) table.fail("tendon_max_force", "must be >= 0");
  j.tendon_damping_ratio = table.number("tendon_damping_ratio", j.tendon_damping_ratio);
  if (!(j.tendon_damping_ratio >= 0.0)) table.fail("tendon_damping_ratio", "must be >= 0");
  j.applied_force = table.vector3("applied_force", j.applied_force);
  if (j.dynamic) {
    if (!table.has("mass") || !(j.mass > 0.0)) table.fail("mass", "coupling = \"dynamic\" needs the body's mass > 0, g");
    if (!table.has("hand")) table.fail("hand", "coupling = \"dynamic\" needs the hand point [x, y, z], cm");
    // tendon_max_force = 0 given on purpose: no tendons (the body moves alone, e.g. under applied_force)
    if (!(j.tendon_max_force > 0.0) && !table.has("tendon_max_force"))
      table.fail("tendon_max_force", "missing: give tendon_max_force or a [muscle] max_isometric_force");
    if (j.tendon_max_force > 0.0)
      for (int node : j.nodes)
        if ((mesh.nodes.row(node).transpose() - j.insertion).norm() < 1e-6)
          table.fail("insertion", "coincides with a node of '" + j.nset + "' (a tendon needs a length)");
    const double inertia = j.inertia > 0.0 ? j.inertia
                                           : (j.mass / 3.0 + j.hand_mass) * (j.hand - j.hinge).squaredNorm();
    if (!(inertia > 0.0)) table.fail("hand", "the inertia is zero: give inertia or a hand away from the hinge");
  }
  return j;
}

/// rotation = [ax, ay, az, degrees] and translation = [x, y, z].
contact::Placement read_placement(TableReader& table) {
  contact::Placement placement;
  if (table.has("rotation")) {
    const std::vector<double> r = table.number_array("rotation");
    if (r.size() != 4) table.fail("rotation", "must be [axis_x, axis_y, axis_z, degrees]");
    const Eigen::Vector3d axis(r[0], r[1], r[2]);
    if (!(axis.norm() > 1e-12)) table.fail("rotation", "the axis must not be zero");
    placement.rotation = contact::axis_angle_rotation(axis, r[3]);
  }
  placement.translation = table.vector3("translation", placement.translation);
  return placement;
}

double radius_of(TableReader& table) {
  const double radius = table.required_number("radius");
  if (!(radius > 0.0)) table.fail("radius", "must be > 0");
  return radius;
}

/// The shape's signed distance in its placed pose.
/// `geometry` takes what the table does not say: a mesh collider's placed triangles.
std::shared_ptr<const contact::SignedDistance> read_shape(TableReader& table, const fs::path& scene_dir,
                                                          int& num_triangles, Fnv1a64& geometry) {
  const std::string shape = table.required_string("shape");
  if (shape == "plane") {
    const Eigen::Vector3d point = table.required_vector3("point");
    const Eigen::Vector3d normal = table.required_vector3("normal");
    if (!(normal.norm() > 1e-12)) table.fail("normal", "must not be zero");
    const contact::Placement at = read_placement(table);
    return std::make_shared<contact::PlaneDistance>(at.apply(point, point), at.rotation * normal);
  }
  if (shape == "sphere") {
    const Eigen::Vector3d centre = table.required_vector3("center");
    const double radius = radius_of(table);
    const contact::Placement at = read_placement(table);
    return std::make_shared<contact::SphereDistance>(at.apply(centre, centre), radius);
  }
  if (shape == "capsule") {
    const Eigen::Vector3d a = table.required_vector3("a"), b = table.required_vector3("b");
    const double radius = radius_of(table);
    if (!((b - a).norm() > 1e-9 * std::max(1.0, radius))) table.fail("b", "must differ from a (a degenerate capsule)");
    const contact::Placement at = read_placement(table);
    const Eigen::Vector3d middle = 0.5 * (a + b);
    return std::make_shared<contact::CapsuleDistance>(at.apply(a, middle), at.apply(b, middle), radius);
  }
  if (shape == "ellipsoid") {
    const Eigen::Vector3d centre = table.required_vector3("center");
    const Eigen::Vector3d radii = table.required_vector3("radii");
    if (!(radii.minCoeff() > 0.0)) table.fail("radii", "every radius must be > 0");
    const contact::Placement at = read_placement(table);
    return std::make_shared<contact::EllipsoidDistance>(at.apply(centre, centre), radii, at.rotation);
  }
  if (shape == "mesh") {
    const std::string name = table.required_string("file");
    const fs::path file = fs::path(name).is_absolute() ? fs::path(name) : scene_dir / name;
    if (!fs::exists(file)) table.fail("file", "collider mesh '" + file.string() + "' does not exist");
    const double scale = table.positive_number("scale", 1.0);
    const contact::Placement at = read_placement(table);
    embed::TriangleMesh mesh;
    try {
      mesh = embed::load_surface(file.string(), scale);
    } catch (const InputError& e) {
      table.fail("file", e.reason());
    }
    for (int v = 0; v < mesh.num_vertices(); ++v)
      mesh.vertices.row(v) = at.apply(mesh.vertices.row(v).transpose(), Eigen::Vector3d::Zero()).transpose();
    for (Eigen::Index i = 0; i < mesh.vertices.size(); ++i) geometry.add(mesh.vertices.data()[i]);
    for (Eigen::Index i = 0; i < mesh.triangles.size(); ++i) geometry.add(mesh.triangles.data()[i]);
    try {
      auto distance = std::make_shared<contact::MeshDistance>(mesh.vertices, mesh.triangles);
      num_triangles = distance->num_triangles();
      return distance;
    } catch (const std::invalid_argument& e) {
      table.fail("file", "'" + file.filename().string() + "': " + e.what());
    }
  }
  table.fail("shape", "unknown shape '" + shape + "' (known: plane, sphere, capsule, ellipsoid, mesh)");
}

ColliderSpec read_collider(TableReader& table, const toml::table& raw, const Scene& scene, const fs::path& scene_dir) {
  ColliderSpec c;
  c.line = table.line_of("shape");
  c.name = table.string("name", "collider " + std::to_string(scene.colliders.size() + 1));
  Fnv1a64 geometry;
  {
    std::ostringstream text;  // the table as toml++ prints it: keys sorted, so stable
    text << raw;
    geometry.add(text.str());
  }
  c.distance = read_shape(table, scene_dir, c.num_triangles, geometry);
  c.geometry_fingerprint = geometry.value();
  c.law.stiffness = table.positive_number("stiffness");
  c.law.margin = table.number("margin", 0.05);
  if (c.law.margin < 0.0) table.fail("margin", "must be >= 0");
  c.damping = table.number("damping", 0.0);
  if (c.damping < 0.0) table.fail("damping", "must be >= 0");
  if (table.has("nset")) {
    c.nodes = node_set(scene.mesh, table);
  } else {
    c.nodes.resize(scene.mesh.num_nodes());
    for (int n = 0; n < scene.mesh.num_nodes(); ++n) c.nodes[n] = n;
  }
  if (table.has("surfaces")) {
    const auto* array = raw.get("surfaces")->as_array();
    if (!array) table.fail("surfaces", "must be an array of [[surface]] names");
    for (const auto& item : *array) {
      const auto* name = item.as_string();
      if (!name) table.fail("surfaces", "must be an array of [[surface]] names");
      const auto found = std::find_if(scene.surfaces.begin(), scene.surfaces.end(),
                                      [&](const SurfaceSpec& s) { return !s.name.empty() && s.name == name->get(); });
      if (found == scene.surfaces.end()) table.fail("surfaces", "unknown surface '" + name->get() + "' (name it in its [[surface]])");
      if (!found->embedded) table.fail("surfaces", "surface '" + name->get() + "' is not embedded (a fixed prop cannot collide)");
      const int index = static_cast<int>(found - scene.surfaces.begin());
      if (std::find(c.surfaces.begin(), c.surfaces.end(), index) == c.surfaces.end()) c.surfaces.push_back(index);
    }
    table.number_array_used("surfaces");
  }
  return c;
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
    if (sim.rtol >= 1.0) table.fail("rtol", "must be below 1 (a relative error)");
    sim.atol = table.positive_number("atol", sim.atol);
    sim.max_step = table.number("max_step", sim.max_step);
    if (sim.max_step < 0.0) table.fail("max_step", "must be >= 0");
    sim.max_num_steps = table.integer("max_num_steps", sim.max_num_steps);
    if (sim.max_num_steps < 1) table.fail("max_num_steps", "must be >= 1");
    sim.method = table.string("method", sim.method);
    if (sim.method != "bdf" && sim.method != "adams") table.fail("method", "must be \"bdf\" or \"adams\"");
    sim.linear_solver = table.string("linear_solver", sim.linear_solver);
    if (sim.linear_solver != "reduced" && sim.linear_solver != "reduced_embedded" && sim.linear_solver != "dense" &&
        sim.linear_solver != "klu")
      table.fail("linear_solver", "must be \"reduced\", \"reduced_embedded\", \"klu\" or \"dense\"");
    const std::string mass_matrix = table.string("mass_matrix", "consistent");
    if (mass_matrix != "consistent" && mass_matrix != "lumped")
      table.fail("mass_matrix", "must be \"consistent\" or \"lumped\"");
    sim.lumped_mass = mass_matrix == "lumped";
    if (table.has("atol_velocity")) sim.atol_velocity = table.positive_number("atol_velocity");
    sim.newton_matrix = table.string("newton_matrix", sim.newton_matrix);
    if (sim.newton_matrix != "exact" && sim.newton_matrix != "symmetric")
      table.fail("newton_matrix", "must be \"exact\" or \"symmetric\"");
    if (table.has("max_steps_between_setups")) {
      sim.max_steps_between_setups = table.integer("max_steps_between_setups", 0);
      if (sim.max_steps_between_setups < 1) table.fail("max_steps_between_setups", "must be >= 1");
    }
    if (table.has("max_steps_between_jacobians")) {
      sim.max_steps_between_jacobians = table.integer("max_steps_between_jacobians", 0);
      if (sim.max_steps_between_jacobians < 1) table.fail("max_steps_between_jacobians", "must be >= 1");
    }
    if (table.has("max_gamma_change")) sim.max_gamma_change = table.positive_number("max_gamma_change");
    if (table.has("max_order")) {
      sim.max_order = static_cast<int>(table.integer("max_order", 0));
      const int highest = sim.method == "adams" ? 12 : 5;
      if (sim.max_order < 1 || sim.max_order > highest)
        table.fail("max_order", "must be a whole number from 1 to " + std::to_string(highest) + " for " + sim.method);
    }
    sim.stability_limit_detection = table.boolean("stability_limit_detection", false);
    if (sim.stability_limit_detection && sim.method != "bdf")
      table.fail("stability_limit_detection", "applies to method = \"bdf\" only");
    table.finish();
  }

  if (const auto* muscle_table = top.subtable("muscle")) {
    TableReader table(*muscle_table, path, "[muscle]");
    scene.muscle = read_muscle(table, *muscle_table, scene.mesh);
    table.finish();
  }

  for (const auto* item : top.table_array("tendon")) {
    TableReader table(*item, path, "[[tendon]]");
    scene.tendons.push_back(read_tendon(table, *item, scene.mesh, scene.muscle ? scene.muscle->max_isometric_force : 0.0));
    if (scene.tendons.back().measure) {
      if (scene.measured_tendon >= 0) table.fail("measure", "only one [[tendon]] group may be measured");
      scene.measured_tendon = static_cast<int>(scene.tendons.size()) - 1;
    }
    table.finish();
  }
  // without an explicit choice, the last group (the clamp, by convention) is measured
  if (scene.measured_tendon < 0 && !scene.tendons.empty()) scene.measured_tendon = static_cast<int>(scene.tendons.size()) - 1;

  if (const auto* release_table = top.subtable("quick_release")) {
    TableReader table(*release_table, path, "[quick_release]");
    QuickReleaseSpec q;
    q.release_time = table.positive_number("release_time", q.release_time);
    q.shortening = table.positive_number("shortening", q.shortening);
    q.release_duration = table.positive_number("release_duration", q.release_duration);
    if (q.release_time + q.release_duration >= scene.simulation.duration)
      table.fail("release_time", "the release must end before [simulation] duration");
    table.finish();
    scene.quick_release = q;
  }

  if (const auto* joint_table = top.subtable("joint")) {
    TableReader table(*joint_table, path, "[joint]");
    scene.joint = read_joint(table, scene.mesh, scene.muscle ? &*scene.muscle : nullptr);
    table.finish();
  }

  for (const auto* item : top.table_array("surface")) {
    TableReader table(*item, path, "[[surface]]");
    SurfaceSpec surface;
    surface.line = table.line_of("file");
    surface.name = table.string("name", "");
    for (const auto& other : scene.surfaces)
      if (!surface.name.empty() && other.name == surface.name)
        table.fail("name", "another [[surface]] is already named '" + surface.name + "'");
    const std::string name = table.required_string("file");
    const fs::path file = fs::path(name).is_absolute() ? fs::path(name) : scene_dir / name;
    if (!fs::exists(file)) table.fail("file", "surface file '" + file.string() + "' does not exist");
    surface.file = file.string();
    surface.color = table.color("color", surface.color);
    surface.specular = table.number("specular", surface.specular);
    surface.embedded = table.boolean("embedded", surface.embedded);
    surface.tolerance = table.positive_number("tolerance", surface.tolerance);
    surface.scale = table.positive_number("scale", surface.scale);
    surface.body = table.string("body", "");
    if (!surface.body.empty()) {
      if (!scene.joint || scene.joint->name != surface.body)
        table.fail("body", "no [joint] named '" + surface.body + "' (body = the joint's name)");
      if (surface.embedded) table.fail("body", "only a prop (embedded = false) rides on a joint's body");
    }
    table.finish();
    scene.surfaces.push_back(surface);
  }

  for (const auto* item : top.table_array("collider")) {
    TableReader table(*item, path, "[[collider]]");
    scene.colliders.push_back(read_collider(table, *item, scene, scene_dir));
    table.finish();
  }

  if (const auto* camera_table = top.subtable("camera")) {
    TableReader table(*camera_table, path, "[camera]");
    auto& c = scene.camera;
    c.line = table.line_of("");
    for (auto [key, value] : {std::pair{"eye", &c.eye}, std::pair{"target", &c.target}, std::pair{"up", &c.up}})
      if (table.has(key)) *value = table.required_vector3(key);
    c.fov_deg = table.positive_number("fov_deg", c.fov_deg);
    if (c.fov_deg >= 170.0) table.fail("fov_deg", "must be below 170");
    if (c.up && c.up->norm() < 1e-12) table.fail("up", "must not be zero");
    if (c.eye && c.target && (*c.eye - *c.target).norm() < 1e-9) table.fail("eye", "must differ from target");
    if (c.eye && c.target && c.up && c.up->cross(*c.eye - *c.target).norm() < 1e-9 * c.up->norm())
      table.fail("up", "must not be parallel to the view direction");
    table.finish();
  }

  for (const auto* item : top.table_array("light")) {
    TableReader table(*item, path, "[[light]]");
    LightSpec light;
    light.direction = table.vector3("direction", light.direction);
    if (light.direction.norm() < 1e-12) table.fail("direction", "must not be zero");
    light.color = table.vector3("color", light.color);
    if ((light.color.array() < 0.0).any()) table.fail("color", "must not be negative");
    light.intensity = table.number("intensity", light.intensity);
    if (light.intensity < 0.0) table.fail("intensity", "must be >= 0");
    light.shadow = table.boolean("shadow", light.shadow);
    table.finish();
    scene.lights.push_back(light);
  }

  if (const auto* render_table = top.subtable("render")) {
    TableReader table(*render_table, path, "[render]");
    auto& r = scene.render;
    r.fps = table.positive_number("fps", r.fps);
    const long width = table.integer("width", r.width), height = table.integer("height", r.height);
    if (width < 2 || width > 8192) table.fail("width", "must lie in 2..8192");
    if (height < 2 || height > 8192) table.fail("height", "must lie in 2..8192");
    r.width = static_cast<int>(width);
    r.height = static_cast<int>(height);
    const long msaa = table.integer("msaa", r.msaa);
    if (msaa != 1 && msaa != 2 && msaa != 4 && msaa != 8) table.fail("msaa", "must be 1, 2, 4 or 8");
    r.msaa = static_cast<int>(msaa);
    r.arrows = table.boolean("arrows", r.arrows);
    if (table.has("arrow_length")) r.arrow_length = table.positive_number("arrow_length");
    r.arrow_scale = table.number("arrow_scale", r.arrow_scale);
    if (r.arrow_scale < 0.0) table.fail("arrow_scale", "must be >= 0");
    if (table.has("arrow_radius")) r.arrow_radius = table.positive_number("arrow_radius");
    r.arrow_color = table.color("arrow_color", r.arrow_color);
    r.wireframe = table.boolean("wireframe", r.wireframe);
    r.wireframe_color = table.color("wireframe_color", r.wireframe_color);
    if (table.has("mesh_surface")) r.mesh_surface = table.boolean("mesh_surface", false);
    r.mesh_color = table.color("mesh_color", r.mesh_color);
    r.background = table.color("background", r.background);
    r.ground = table.boolean("ground", r.ground);
    if (table.has("ground_height")) r.ground_height = table.required_number("ground_height");
    r.ground_color = table.color("ground_color", r.ground_color);
    table.finish();
  }

  top.finish();
  return scene;
}

}  // namespace myofem::scene
