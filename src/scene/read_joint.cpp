#include <cmath>
#include <string>
#include <vector>

#include "scene/mesh_sets.hpp"
#include "scene/table_readers.hpp"

namespace myofem::scene {

namespace {

double degrees(double radians) { return radians * 180.0 / M_PI; }
double radians(double degrees) { return degrees * M_PI / 180.0; }

}  // namespace

namespace {

/// A [[joint.tendons]] entry: one muscle's tendons to the body.
JointTendonSpec read_joint_tendons(TableReader& table, const Scene& scene, const JointSpec& joint) {
  JointTendonSpec t;
  t.muscle = entry_muscle(scene, table);
  t.nset = table.required_string("nset");
  t.nodes = muscle_node_set(scene, table, t.muscle);
  t.insertion = table.required_vector3("insertion");
  const Eigen::Vector3d arm = t.insertion - joint.hinge;
  if ((arm - joint.axis.dot(arm) * joint.axis).norm() < 1e-6) table.fail("insertion", "must not lie on the hinge axis");
  for (int node : t.nodes)
    if ((scene.mesh.nodes.row(node).transpose() - t.insertion).norm() < 1e-6)
      table.fail("insertion", "coincides with a node of '" + t.nset + "' (a tendon needs a length)");
  const auto& fibers = scene.muscles[t.muscle].fibers;
  t.max_force = table.positive_number("max_force", fibers ? fibers->max_isometric_force : 0.0);
  if (!(t.max_force > 0.0)) table.fail("max_force", "missing: give max_force or the muscle's [muscles.fibers] max_isometric_force");
  t.rest_length = table.number("rest_length", t.rest_length);
  if (t.rest_length < 0.0) table.fail("rest_length", "must be > 0 (or 0: each node's rest distance)");
  t.damping_ratio = table.number("damping_ratio", joint.tendon_damping_ratio);
  if (!(t.damping_ratio >= 0.0)) table.fail("damping_ratio", "must be >= 0");
  return t;
}

}  // namespace

JointSpec read_joint(TableReader& table, const Scene& scene) {
  const fem::Mesh& mesh = scene.mesh;
  const MuscleSpec* muscle = scene.muscle ? &*scene.muscle : nullptr;
  JointSpec j;
  j.name = table.string("name", j.name);
  if (j.name.empty()) table.fail("name", "must not be empty");
  j.coupling = table.choice("coupling", j.coupling);
  const bool dynamic = j.coupling == Coupling::dynamic;
  j.hinge = table.required_vector3("hinge");
  j.axis = table.required_vector3("axis");
  if (j.axis.norm() < 1e-12) table.fail("axis", "must not be zero");
  j.axis.normalize();
  // the tendons' own damping: the joint's tendons' (one muscle), or each [[joint.tendons]] entry's default
  j.tendon_damping_ratio = table.number("tendon_damping_ratio", j.tendon_damping_ratio);
  if (!(j.tendon_damping_ratio >= 0.0)) table.fail("tendon_damping_ratio", "must be >= 0");
  if (scene.has_muscles()) {
    // several muscles: each driving one's tendons in its own entry
    for (const char* key : {"insertion", "nset", "tendon_max_force", "tendon_rest_length"})
      if (table.has(key))
        table.fail(key, "in a scene of several muscles the tendons that drive the body are [[joint.tendons]] entries "
                        "(muscle, nset, insertion, max_force, rest_length)");
    for (const toml::table* item : table.table_array("tendons")) {
      TableReader entry(*item, table.file(), "[[joint.tendons]]");
      j.tendons.push_back(read_joint_tendons(entry, scene, j));
      entry.finish();
    }
    if (j.tendons.empty()) table.fail("tendons", "missing: a [[joint.tendons]] entry for each muscle that drives the body");
    if (j.coupling == Coupling::kinematic && j.tendons.size() > 1)
      table.fail("coupling", "a kinematic joint follows one muscle's end: give one [[joint.tendons]] entry, or "
                             "coupling = \"dynamic\"");
    j.insertion = j.tendons.front().insertion;
    j.nset = j.tendons.front().nset;
    j.nodes = j.tendons.front().nodes;
    j.tendon_max_force = j.tendons.front().max_force;
    j.tendon_rest_length = j.tendons.front().rest_length;
  } else {
    j.insertion = table.required_vector3("insertion");
    const Eigen::Vector3d arm = j.insertion - j.hinge;
    if ((arm - j.axis.dot(arm) * j.axis).norm() < 1e-6) table.fail("insertion", "must not lie on the hinge axis");
    j.nset = table.required_string("nset");
    j.nodes = node_set(mesh, table);
  }
  j.rest_angle = radians(table.number("rest_angle_deg", degrees(j.rest_angle)));
  if (table.has("limits_deg")) {
    const std::vector<double> limits = table.number_array("limits_deg");
    if (limits.size() != 2 || !(limits[0] < limits[1]) || limits[1] - limits[0] > 360.0)
      table.fail("limits_deg", "must be [min, max] with min < max, at most 360 degrees apart");
    j.min_angle = radians(limits[0]);
    j.max_angle = radians(limits[1]);
  }
  j.initial_angle = radians(table.number("initial_angle_deg", degrees(j.rest_angle)));
  if (j.initial_angle < j.min_angle || j.initial_angle > j.max_angle)
    table.fail("initial_angle_deg", "must lie within limits_deg");

  // the body's dynamics (read in both modes, so one key switches a scene)
  j.mass = table.number("mass", j.mass);
  if (j.mass < 0.0) table.fail("mass", "must be >= 0");
  j.hand = table.vector3("hand", j.insertion);
  j.center_of_mass = table.vector3("center_of_mass", 0.5 * (j.hinge + j.hand));
  j.inertia = table.number("inertia", j.inertia);
  if (j.inertia < 0.0) table.fail("inertia", "must be >= 0 (0: a uniform rod from the hinge to the hand)");
  j.hand_mass = table.number("hand_mass", j.hand_mass);
  if (j.hand_mass < 0.0) table.fail("hand_mass", "must be >= 0");
  j.damping = table.number("damping", j.damping);
  if (j.damping < 0.0) table.fail("damping", "must be >= 0");
  j.limit_stiffness = table.number("limit_stiffness", j.limit_stiffness);
  if (j.limit_stiffness < 0.0) table.fail("limit_stiffness", "must be >= 0");
  if (!scene.has_muscles()) {
    j.tendon_rest_length = table.number("tendon_rest_length", j.tendon_rest_length);
    if (j.tendon_rest_length < 0.0) table.fail("tendon_rest_length", "must be > 0 (or 0: each node's rest distance)");
    j.tendon_max_force = table.number("tendon_max_force", muscle ? muscle->max_isometric_force : 0.0);
    if (j.tendon_max_force < 0.0) table.fail("tendon_max_force", "must be >= 0");
  }
  j.applied_force = table.vector3("applied_force", j.applied_force);
  if (dynamic && scene.has_muscles()) {
    if (!table.has("mass") || !(j.mass > 0.0)) table.fail("mass", "coupling = \"dynamic\" needs the body's mass > 0, g");
    if (!table.has("hand")) table.fail("hand", "coupling = \"dynamic\" needs the hand point [x, y, z], cm");
    const double inertia = j.inertia > 0.0 ? j.inertia
                                           : (j.mass / 3.0 + j.hand_mass) * (j.hand - j.hinge).squaredNorm();
    if (!(inertia > 0.0)) table.fail("hand", "the inertia is zero: give inertia or a hand away from the hinge");
  } else if (dynamic) {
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

}  // namespace myofem::scene
