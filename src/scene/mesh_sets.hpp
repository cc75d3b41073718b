#pragma once
/// @file mesh_sets.hpp
/// A table's reference to one of the mesh's node or element sets, by name.

#include <string>
#include <vector>

#include "fem/mesh.hpp"
#include "scene/table_reader.hpp"

namespace myofem::scene {

/// The node indices of the set `nset` names; fails for an unknown set or
/// one left without nodes (a set of dropped nodes, which no element uses).
std::vector<int> node_set(const fem::Mesh& mesh, TableReader& table);

/// The element indices of the set `key` names; every element when the key
/// is absent.
std::vector<int> element_set(const fem::Mesh& mesh, TableReader& table, const std::string& key);

}  // namespace myofem::scene
