// The tables of supports and loads: [gravity], [[fixed]], [[nodal_load]], [damping].

#include "scene/mesh_sets.hpp"
#include "scene/table_readers.hpp"

namespace myofem::scene {

Eigen::Vector3d read_gravity(TableReader& table) { return table.required_vector3("acceleration"); }

FixedSet read_fixed(TableReader& table, const Scene& scene) {
  FixedSet set;
  set.muscle = entry_muscle(scene, table);
  set.nset = table.required_string("nset");
  set.nodes = muscle_node_set(scene, table, set.muscle);
  return set;
}

NodalLoad read_nodal_load(TableReader& table, const Scene& scene) {
  NodalLoad load;
  load.muscle = entry_muscle(scene, table);
  load.nset = table.required_string("nset");
  load.nodes = muscle_node_set(scene, table, load.muscle);
  load.force = table.required_vector3("force");
  return load;
}

RayleighDamping read_damping(TableReader& table) {
  RayleighDamping damping;
  damping.mass = table.number("mass", damping.mass);
  damping.stiffness = table.number("stiffness", damping.stiffness);
  if (damping.mass < 0.0) table.fail("mass", "must be >= 0");
  if (damping.stiffness < 0.0) table.fail("stiffness", "must be >= 0");
  return damping;
}

}  // namespace myofem::scene
