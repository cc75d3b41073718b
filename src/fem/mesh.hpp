#pragma once
/// @file mesh.hpp
/// The reference configuration of a 20-node hexahedral mesh, as read from an
/// Abaqus/CalculiX deck or generated. Node and element ids of the input file
/// are kept so that every output can speak in them.

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

#include "fem/hex20.hpp"

namespace myofem::fem {

/// Element connectivity: one row per element, node indices (0-based rows of
/// Mesh::nodes) in C3D20 order.
using Connectivity = Eigen::Matrix<int, Eigen::Dynamic, hex20::num_nodes, Eigen::RowMajor>;

struct Mesh {
  /// #nodes x 3 reference coordinates, cm.
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> nodes;
  /// #nodes ids of the nodes in the input file.
  std::vector<long> node_ids;
  /// #elements x 20 node indices.
  Connectivity elements;
  /// #elements ids of the elements in the input file.
  std::vector<long> element_ids;
  /// Named node sets (upper case), as sorted unique node indices.
  std::map<std::string, std::vector<int>> node_sets;
  /// Named element sets (upper case), as sorted unique element indices.
  std::map<std::string, std::vector<int>> element_sets;
  /// Ids of the input file's nodes that no element uses, which were dropped.
  std::vector<long> unused_node_ids;
  /// The file the mesh came from (empty when generated), for messages.
  std::string source_file;

  int num_nodes() const { return static_cast<int>(nodes.rows()); }
  int num_elements() const { return static_cast<int>(elements.rows()); }
  int num_dofs() const { return 3 * num_nodes(); }

  /// The node (element) set called `name`, any case; null when there is none.
  const std::vector<int>* find_node_set(const std::string& name) const;
  const std::vector<int>* find_element_set(const std::string& name) const;

  /// Reference coordinates of element e's nodes, 20 x 3, cm.
  hex20::NodeCoords element_coords(int element) const;
};

}  // namespace myofem::fem
