#include "fem/mesh_parts.hpp"

#include <numeric>

namespace myofem::fem {

namespace {

int find_root(std::vector<int>& parent, int node) {
  while (parent[static_cast<std::size_t>(node)] != node) {
    // path halving keeps the trees flat
    int& up = parent[static_cast<std::size_t>(node)];
    up = parent[static_cast<std::size_t>(up)];
    node = up;
  }
  return node;
}

}  // namespace

MeshParts mesh_parts(const Mesh& mesh) {
  const int num_nodes = mesh.num_nodes();
  std::vector<int> parent(static_cast<std::size_t>(num_nodes));
  std::iota(parent.begin(), parent.end(), 0);
  for (int e = 0; e < mesh.num_elements(); ++e) {
    const int first = find_root(parent, mesh.elements(e, 0));
    for (int k = 1; k < mesh.elements.cols(); ++k) {
      const int root = find_root(parent, mesh.elements(e, k));
      if (root != first) parent[static_cast<std::size_t>(root)] = first;
    }
  }
  MeshParts parts;
  parts.part_of_node.assign(static_cast<std::size_t>(num_nodes), -1);
  std::vector<int> part_of_root(static_cast<std::size_t>(num_nodes), -1);
  for (int e = 0; e < mesh.num_elements(); ++e) {
    const int root = find_root(parent, mesh.elements(e, 0));
    if (part_of_root[static_cast<std::size_t>(root)] < 0) {
      part_of_root[static_cast<std::size_t>(root)] = parts.num_parts();
      parts.first_element.push_back(e);
    }
  }
  for (int n = 0; n < num_nodes; ++n)
    parts.part_of_node[static_cast<std::size_t>(n)] = part_of_root[static_cast<std::size_t>(find_root(parent, n))];
  return parts;
}

}  // namespace myofem::fem
