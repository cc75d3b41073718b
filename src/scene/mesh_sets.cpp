#include "scene/mesh_sets.hpp"

namespace myofem::scene {

std::vector<int> node_set(const fem::Mesh& mesh, TableReader& table) {
  const std::string name = table.required_string("nset");
  const std::vector<int>* set = mesh.find_node_set(name);
  if (!set) table.fail("nset", "unknown node set '" + name + "'");
  // a set of only dropped nodes (no element uses them) ends up here too
  if (set->empty()) table.fail("nset", "node set '" + name + "' has no node of an element");
  return *set;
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

int entry_muscle(const Scene& scene, TableReader& table) {
  if (!scene.has_muscles()) {
    if (table.has("muscle")) table.fail("muscle", "the scene has one muscle ([mesh]); several are named in [[muscles]]");
    return 0;
  }
  if (!table.has("muscle"))
    table.fail("muscle", "missing: the scene has several muscles; say which one this entry is of (muscle = \"" +
                             scene.muscles.front().name + "\", ...)");
  const std::string name = table.required_string("muscle");
  const int index = scene.find_muscle(name);
  if (index < 0) {
    std::string known;
    for (const auto& m : scene.muscles) known += (known.empty() ? "" : ", ") + m.name;
    table.fail("muscle", "no muscle named '" + name + "' (the [[muscles]] are " + known + ")");
  }
  return index;
}

std::vector<int> muscle_node_set(const Scene& scene, TableReader& table, int muscle) {
  if (!scene.has_muscles()) return node_set(scene.mesh, table);
  const MuscleEntry& entry = scene.muscles[muscle];
  std::vector<int> nodes = node_set(entry.mesh, table);
  for (int& node : nodes) node += entry.first_node;
  return nodes;
}

std::vector<int> muscle_nodes(const Scene& scene, int muscle) {
  const int first = scene.has_muscles() ? scene.muscles[muscle].first_node : 0;
  const int count = scene.has_muscles() ? scene.muscles[muscle].mesh.num_nodes() : scene.mesh.num_nodes();
  std::vector<int> nodes(count);
  for (int n = 0; n < count; ++n) nodes[n] = first + n;
  return nodes;
}

}  // namespace myofem::scene
