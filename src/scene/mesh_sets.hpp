#pragma once
/// @file mesh_sets.hpp
/// A table's reference to one of the mesh's node or element sets, by name.

#include <string>
#include <vector>

#include "fem/mesh.hpp"
#include "scene/scene.hpp"
#include "scene/table_reader.hpp"

namespace myofem::scene {

/// The node indices of the set `nset` names; fails for an unknown set or
/// one left without nodes (a set of dropped nodes, which no element uses).
std::vector<int> node_set(const fem::Mesh& mesh, TableReader& table);

/// The element indices of the set `key` names; every element when the key
/// is absent.
std::vector<int> element_set(const fem::Mesh& mesh, TableReader& table, const std::string& key);

/// Which of the scene's muscles an entry is of: in a scene of [[muscles]]
/// its `muscle = NAME`, required there (the entry fails without it); in a
/// single-muscle scene muscle 0, and the key is refused.
int entry_muscle(const Scene& scene, TableReader& table);

/// The nodes of the entry's `nset` as node indices of Scene::mesh: the
/// mesh's set, or in a scene of [[muscles]] the set of that muscle's own
/// mesh (its nodes after the muscles before it).
std::vector<int> muscle_node_set(const Scene& scene, TableReader& table, int muscle);

/// Every node of muscle `muscle`, as node indices of Scene::mesh.
std::vector<int> muscle_nodes(const Scene& scene, int muscle);

}  // namespace myofem::scene
