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

}  // namespace myofem::scene
