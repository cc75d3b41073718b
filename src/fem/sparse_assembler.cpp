#include "fem/sparse_assembler.hpp"

#include <algorithm>

#include "util/profiler.hpp"

namespace myofem::fem {

namespace {

/// For each node, the sorted distinct nodes sharing an element with it
/// (itself included), as compressed lists: neighbours[start[n] .. start[n + 1]).
void node_neighbours(const Mesh& mesh, std::vector<int>& start, std::vector<int>& neighbours) {
  const int num_nodes = mesh.num_nodes();
  const int num_elements = mesh.num_elements();
  // the elements of each node, compressed the same way
  std::vector<int> element_start(num_nodes + 1, 0);
  for (int e = 0; e < num_elements; ++e)
    for (int a = 0; a < hex20::num_nodes; ++a) ++element_start[mesh.elements(e, a) + 1];
  for (int n = 0; n < num_nodes; ++n) element_start[n + 1] += element_start[n];
  std::vector<int> node_elements(element_start.back());
  std::vector<int> fill(element_start.begin(), element_start.end() - 1);
  for (int e = 0; e < num_elements; ++e)
    for (int a = 0; a < hex20::num_nodes; ++a) node_elements[fill[mesh.elements(e, a)]++] = e;

  start.assign(num_nodes + 1, 0);
  neighbours.clear();
  neighbours.reserve(node_elements.size() * hex20::num_nodes / 2);
  for (int n = 0; n < num_nodes; ++n) {
    const auto first = static_cast<std::ptrdiff_t>(neighbours.size());
    for (int k = element_start[n]; k < element_start[n + 1]; ++k)
      for (int a = 0; a < hex20::num_nodes; ++a) neighbours.push_back(mesh.elements(node_elements[k], a));
    std::sort(neighbours.begin() + first, neighbours.end());
    neighbours.erase(std::unique(neighbours.begin() + first, neighbours.end()), neighbours.end());
    start[n + 1] = static_cast<int>(neighbours.size());
  }
}

}  // namespace

SparseAssembler::SparseAssembler(const Mesh& mesh, const DofMap& dofs) {
  MYOFEM_PROFILE_SCOPE("assembly.pattern");
  const int num_elements = mesh.num_elements();
  constexpr int nd = hex20::num_dofs;
  m_size = dofs.num_free();
  m_element_dofs.resize(static_cast<std::size_t>(num_elements) * nd);
  for (int e = 0; e < num_elements; ++e)
    for (int a = 0; a < hex20::num_nodes; ++a)
      for (int d = 0; d < hex20::dim; ++d)
        m_element_dofs[e * nd + 3 * a + d] = dofs.free_index(3 * mesh.elements(e, a) + d);

  // Straight from the node neighbourhoods, without triplets: free indices
  // grow with full ones, so a node's column rows are its sorted neighbours'
  // free DOFs, the same for each of its own DOFs.
  std::vector<int> start, neighbours;
  node_neighbours(mesh, start, neighbours);
  std::vector<int> rows;
  m_outer.assign(static_cast<std::size_t>(m_size) + 1, 0);
  m_inner.clear();
  for (int n = 0; n < mesh.num_nodes(); ++n) {
    rows.clear();
    for (int k = start[n]; k < start[n + 1]; ++k)
      for (int d = 0; d < hex20::dim; ++d)
        if (const int row = dofs.free_index(3 * neighbours[k] + d); row >= 0) rows.push_back(row);
    for (int d = 0; d < hex20::dim; ++d) {
      const int column = dofs.free_index(3 * n + d);
      if (column < 0) continue;
      m_inner.insert(m_inner.end(), rows.begin(), rows.end());
      m_outer[column + 1] = static_cast<int>(m_inner.size());
    }
  }

  // value slot of each element entry: one binary search per node pair, as a
  // node's free rows are consecutive in every column
  m_element_slots.resize(static_cast<std::size_t>(num_elements) * nd * nd);
  for (int e = 0; e < num_elements; ++e) {
    const int* ed = element_free_dofs(e);
    int* slots = &m_element_slots[static_cast<std::size_t>(e) * nd * nd];
    for (int j = 0; j < nd; ++j) {
      int* column_slots = slots + j * nd;
      if (ed[j] < 0) {
        std::fill(column_slots, column_slots + nd, -1);
        continue;
      }
      const int* begin = m_inner.data() + m_outer[ed[j]];
      const int* end = m_inner.data() + m_outer[ed[j] + 1];
      for (int b = 0; b < hex20::num_nodes; ++b) {
        int next = -1;  // slot of the node's next free row
        for (int d = 0; d < hex20::dim; ++d) {
          const int i = 3 * b + d;
          if (ed[i] < 0) {
            column_slots[i] = -1;
            continue;
          }
          if (next < 0) next = static_cast<int>(std::lower_bound(begin, end, ed[i]) - m_inner.data());
          column_slots[i] = next++;
        }
      }
    }
  }
}

SparseMatrix SparseAssembler::zero_matrix() const {
  SparseMatrix matrix(m_size, m_size);
  matrix.resizeNonZeros(static_cast<Eigen::Index>(m_inner.size()));
  std::copy(m_outer.begin(), m_outer.end(), matrix.outerIndexPtr());
  std::copy(m_inner.begin(), m_inner.end(), matrix.innerIndexPtr());
  std::fill_n(matrix.valuePtr(), m_inner.size(), 0.0);
  return matrix;
}

SparseMatrix SparseAssembler::diagonal_matrix(const Eigen::VectorXd& diagonal) const {
  SparseMatrix matrix = zero_matrix();
  for (int column = 0; column < m_size; ++column) {
    const int* begin = m_inner.data() + m_outer[column];
    const int* end = m_inner.data() + m_outer[column + 1];
    const int* hit = std::lower_bound(begin, end, column);
    // every free DOF couples with itself in its own elements; a DOF of no element has an empty column
    if (hit != end && *hit == column) matrix.valuePtr()[hit - m_inner.data()] = diagonal[column];
  }
  return matrix;
}

void SparseAssembler::add_element_matrix(int element, const hex20::ElementMatrix& matrix,
                                         SparseMatrix& target) const {
  constexpr int nd = hex20::num_dofs;
  double* values = target.valuePtr();
  const int* slots = &m_element_slots[static_cast<std::size_t>(element) * nd * nd];
  // column-major walk matches both the slot layout and Eigen's storage
  for (int j = 0; j < nd; ++j)
    for (int i = 0; i < nd; ++i) {
      const int slot = slots[j * nd + i];
      if (slot >= 0) values[slot] += matrix(i, j);
    }
}

void SparseAssembler::add_element_vector(int element, const hex20::ElementVector& vector,
                                         Eigen::VectorXd& target) const {
  const int* ed = element_free_dofs(element);
  for (int i = 0; i < hex20::num_dofs; ++i)
    if (ed[i] >= 0) target[ed[i]] += vector[i];
}

}  // namespace myofem::fem
