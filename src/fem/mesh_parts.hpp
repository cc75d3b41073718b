#pragma once
/// @file mesh_parts.hpp
/// The connected parts of a mesh: elements that share a node belong to one
/// part. Each part moves as a rigid body unless something holds it, so a
/// mesh of two disjoint blocks has twelve rigid-body motions, not six.

#include <vector>

#include "fem/mesh.hpp"

namespace myofem::fem {

struct MeshParts {
  std::vector<int> part_of_node;   ///< #nodes, part index of each node
  std::vector<int> first_element;  ///< #parts, the lowest element index in each part
  int num_parts() const { return static_cast<int>(first_element.size()); }
};

/// Parts numbered in the order of their first element. Every node of a
/// mesh is used by an element (the readers drop the others).
MeshParts mesh_parts(const Mesh& mesh);

}  // namespace myofem::fem
