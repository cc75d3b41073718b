#pragma once
// A tapered muscle for the force-split tests: the structured box mesh with
// its cross-section scaled linearly along z (a truncated pyramid). Every
// longitudinal edge line stays straight and every mid-node at its edge's
// midpoint, so the 20-node bricks represent the shape exactly.

#include <ostream>

#include "fem/box_mesh.hpp"

namespace myofem::testing {

/// The box [-w/2, w/2] x [-d/2, d/2] x [0, length] in `divisions` bricks,
/// x and y scaled by 1 at z = 0 down to `end_scale` at z = length.
inline fem::Mesh tapered_box(const Eigen::Vector3d& size, const Eigen::Vector3i& divisions, double end_scale) {
  fem::Mesh mesh = fem::generate_box(size, divisions, {-0.5 * size.x(), -0.5 * size.y(), 0.0});
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    const double scale = 1.0 + (end_scale - 1.0) * mesh.nodes(n, 2) / size.z();
    mesh.nodes(n, 0) *= scale;
    mesh.nodes(n, 1) *= scale;
  }
  return mesh;
}

/// The mesh as an Abaqus/CalculiX deck: nodes, C3D20 elements, node sets.
inline void write_inp(const fem::Mesh& mesh, std::ostream& out) {
  out.precision(17);
  out << "*NODE\n";
  for (int n = 0; n < mesh.num_nodes(); ++n)
    out << mesh.node_ids[n] << ", " << mesh.nodes(n, 0) << ", " << mesh.nodes(n, 1) << ", " << mesh.nodes(n, 2) << "\n";
  out << "*ELEMENT, TYPE=C3D20, ELSET=EALL\n";
  for (int e = 0; e < mesh.num_elements(); ++e) {
    out << mesh.element_ids[e];
    for (int k = 0; k < fem::hex20::num_nodes; ++k) out << (k == 15 ? ",\n" : ", ") << mesh.node_ids[mesh.elements(e, k)];
    out << "\n";
  }
  for (const auto& [name, nodes] : mesh.node_sets) {
    out << "*NSET, NSET=" << name << "\n";
    for (std::size_t i = 0; i < nodes.size(); ++i) out << mesh.node_ids[nodes[i]] << (i + 1 == nodes.size() || i % 10 == 9 ? "\n" : ", ");
  }
}

}  // namespace myofem::testing
