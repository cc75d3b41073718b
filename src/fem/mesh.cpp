#include "fem/mesh.hpp"

#include <algorithm>
#include <cctype>

namespace myofem::fem {

namespace {

const std::vector<int>* find_set(const std::map<std::string, std::vector<int>>& sets, std::string name) {
  // Abaqus set names are case-insensitive; sets are stored upper case
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::toupper(c); });
  const auto it = sets.find(name);
  return it == sets.end() ? nullptr : &it->second;
}

}  // namespace

const std::vector<int>* Mesh::find_node_set(const std::string& name) const { return find_set(node_sets, name); }
const std::vector<int>* Mesh::find_element_set(const std::string& name) const { return find_set(element_sets, name); }

hex20::NodeCoords Mesh::element_coords(int element) const {
  hex20::NodeCoords coords;
  for (int i = 0; i < hex20::num_nodes; ++i) coords.row(i) = nodes.row(elements(element, i));
  return coords;
}

}  // namespace myofem::fem
