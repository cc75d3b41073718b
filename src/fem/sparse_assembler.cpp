#include "fem/sparse_assembler.hpp"

#include <algorithm>

namespace myofem::fem {

SparseAssembler::SparseAssembler(const Mesh& mesh, const DofMap& dofs) {
  const int num_elements = mesh.num_elements();
  constexpr int nd = hex20::num_dofs;
  m_element_dofs.resize(static_cast<std::size_t>(num_elements) * nd);
  for (int e = 0; e < num_elements; ++e)
    for (int a = 0; a < hex20::num_nodes; ++a)
      for (int d = 0; d < hex20::dim; ++d)
        m_element_dofs[e * nd + 3 * a + d] = dofs.free_index(3 * mesh.elements(e, a) + d);

  // pattern from the element DOF lists
  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(static_cast<std::size_t>(num_elements) * nd * nd);
  for (int e = 0; e < num_elements; ++e) {
    const int* ed = element_free_dofs(e);
    for (int i = 0; i < nd; ++i) {
      if (ed[i] < 0) continue;
      for (int j = 0; j < nd; ++j)
        if (ed[j] >= 0) triplets.emplace_back(ed[i], ed[j], 0.0);
    }
  }
  m_pattern.resize(dofs.num_free(), dofs.num_free());
  m_pattern.setFromTriplets(triplets.begin(), triplets.end());
  m_pattern.makeCompressed();

  // value slot of each element entry, by binary search in its column
  m_element_slots.assign(static_cast<std::size_t>(num_elements) * nd * nd, -1);
  const int* outer = m_pattern.outerIndexPtr();
  const int* inner = m_pattern.innerIndexPtr();
  for (int e = 0; e < num_elements; ++e) {
    const int* ed = element_free_dofs(e);
    for (int j = 0; j < nd; ++j) {
      if (ed[j] < 0) continue;
      const int* begin = inner + outer[ed[j]];
      const int* end = inner + outer[ed[j] + 1];
      for (int i = 0; i < nd; ++i) {
        if (ed[i] < 0) continue;
        const int* hit = std::lower_bound(begin, end, ed[i]);
        m_element_slots[(static_cast<std::size_t>(e) * nd + j) * nd + i] = static_cast<int>(hit - inner);
      }
    }
  }
}

SparseMatrix SparseAssembler::zero_matrix() const { return m_pattern; }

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
