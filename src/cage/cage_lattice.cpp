#include "cage/cage_lattice.hpp"


namespace myofem::cage {

namespace {

/// A lattice position is a node of the serendipity mesh when at most one of
/// its indices is odd (no face or body centres).
bool is_node(int i, int k, int j) { return (i % 2) + (k % 2) + (j % 2) <= 1; }

}  // namespace

LatticeIndex lattice_index(int ia, int kb, int jc, int node) {
  const auto& n = fem::hex20::natural_coords[node];
  return {2 * ia + 1 + n[0], 2 * kb + 1 + n[1], 2 * jc + 1 + n[2]};
}

fem::Mesh cage_mesh(const CageLattice& lattice, const SweepFrame& frame) {
  const int ni = 2 * lattice.num_a + 1, nk = 2 * lattice.num_b + 1, nj = 2 * lattice.num_c + 1;
  std::vector<int> index(static_cast<std::size_t>(ni * nk * nj), -1);
  const auto slot = [&](int i, int k, int j) { return static_cast<std::size_t>(i + ni * (k + nk * j)); };

  fem::Mesh mesh;
  int num_nodes = 0;
  for (int j = 0; j < nj; ++j)
    for (int k = 0; k < nk; ++k)
      for (int i = 0; i < ni; ++i)
        if (is_node(i, k, j)) index[slot(i, k, j)] = num_nodes++;
  mesh.nodes.resize(num_nodes, 3);
  mesh.node_ids.resize(num_nodes);
  std::vector<int>& origin = mesh.node_sets[origin_set];
  std::vector<int>& insertion = mesh.node_sets[insertion_set];
  std::vector<int>& all = mesh.node_sets[all_nodes_set];
  for (int j = 0; j < nj; ++j)
    for (int k = 0; k < nk; ++k)
      for (int i = 0; i < ni; ++i) {
        const int n = index[slot(i, k, j)];
        if (n < 0) continue;
        const Eigen::Vector2d ab = lattice.levels[j].at(i, k);
        mesh.nodes.row(n) = frame.to_world(Eigen::Vector3d(lattice.level_s[j], ab[0], ab[1])).transpose();
        mesh.node_ids[n] = n + 1;
        all.push_back(n);
        if (j == 0) insertion.push_back(n);
        if (j == nj - 1) origin.push_back(n);
      }

  const int num_elements = lattice.num_a * lattice.num_b * lattice.num_c;
  mesh.elements.resize(num_elements, fem::hex20::num_nodes);
  mesh.element_ids.resize(num_elements);
  std::vector<int>& muscle = mesh.element_sets[muscle_set];
  int e = 0;
  for (int jc = 0; jc < lattice.num_c; ++jc)
    for (int kb = 0; kb < lattice.num_b; ++kb)
      for (int ia = 0; ia < lattice.num_a; ++ia, ++e) {
        for (int node = 0; node < fem::hex20::num_nodes; ++node) {
          const LatticeIndex at = lattice_index(ia, kb, jc, node);
          mesh.elements(e, node) = index[slot(at.i, at.k, at.j)];
        }
        mesh.element_ids[e] = e + 1;
        muscle.push_back(e);
      }
  return mesh;
}

}  // namespace myofem::cage
