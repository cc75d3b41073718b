// A [[collider]]: its shape (plane, sphere, capsule, ellipsoid or a closed
// triangle mesh) placed and checked, its penalty law, and what collides.

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact/capsule_distance.hpp"
#include "contact/ellipsoid_distance.hpp"
#include "contact/mesh_distance.hpp"
#include "contact/placement.hpp"
#include "contact/plane_distance.hpp"
#include "contact/sphere_distance.hpp"
#include "embed/surface_mesh.hpp"
#include "scene/mesh_sets.hpp"
#include "scene/table_readers.hpp"
#include "util/fnv1a.hpp"

namespace myofem::scene {

namespace {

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
std::shared_ptr<const contact::SignedDistance> read_shape(TableReader& table, const std::filesystem::path& scene_dir,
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
    const std::filesystem::path file = table.existing_file("file", scene_dir, "collider mesh");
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

}  // namespace

ColliderSpec read_collider(TableReader& table, const Scene& scene, const std::filesystem::path& scene_dir) {
  ColliderSpec c;
  c.line = table.line_of("shape");
  c.name = table.string("name", "collider " + std::to_string(scene.colliders.size() + 1));
  Fnv1a64 geometry;
  geometry.add(table.text());
  c.distance = read_shape(table, scene_dir, c.num_triangles, geometry);
  c.geometry_fingerprint = geometry.value();
  c.law.stiffness = table.positive_number("stiffness");
  c.law.margin = table.number("margin", c.law.margin);
  if (c.law.margin < 0.0) table.fail("margin", "must be >= 0");
  c.damping = table.number("damping", c.damping);
  if (c.damping < 0.0) table.fail("damping", "must be >= 0");
  // the nodes of one muscle: its nset, or every node of it
  c.muscle = entry_muscle(scene, table);
  c.nodes = table.has("nset") ? muscle_node_set(scene, table, c.muscle) : muscle_nodes(scene, c.muscle);
  if (table.has("surfaces")) {
    for (const std::string& name : table.string_array("surfaces", "must be an array of [[surface]] names")) {
      const auto found = std::find_if(scene.surfaces.begin(), scene.surfaces.end(),
                                      [&](const SurfaceSpec& s) { return !s.name.empty() && s.name == name; });
      if (found == scene.surfaces.end()) table.fail("surfaces", "unknown surface '" + name + "' (name it in its [[surface]])");
      if (!found->embedded) table.fail("surfaces", "surface '" + name + "' is not embedded (a fixed prop cannot collide)");
      if (found->muscle != c.muscle)
        table.fail("surfaces", "surface '" + name + "' rides on muscle '" + scene.muscles[found->muscle].name +
                                   "', not on this collider's '" + scene.muscles[c.muscle].name + "'");
      const int index = static_cast<int>(found - scene.surfaces.begin());
      if (std::find(c.surfaces.begin(), c.surfaces.end(), index) == c.surfaces.end()) c.surfaces.push_back(index);
    }
  }
  return c;
}

}  // namespace myofem::scene
