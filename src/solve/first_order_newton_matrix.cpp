#include "solve/first_order_newton_matrix.hpp"

#include <stdexcept>

namespace myofem::solve {

FirstOrderNewtonMatrix::FirstOrderNewtonMatrix(const SparseMatrix& mass)
    : m_mass(mass), m_size(static_cast<int>(mass.rows())), m_num_mass_entries(mass.nonZeros()), m_stiffness(mass),
      m_damping(mass) {
  if (!mass.isCompressed() || mass.rows() != mass.cols())
    throw std::invalid_argument("FirstOrderNewtonMatrix: the mass matrix must be square and compressed");
  const int n = m_size;
  const int* starts = mass.outerIndexPtr();
  const int* rows = mass.innerIndexPtr();
  m_column_starts.reserve(2 * n + 1);
  m_row_indices.reserve(2 * n + 2 * mass.nonZeros());
  m_column_starts.push_back(0);
  // u columns j: I at row j, then g K(:, j) at rows n + ...; v columns n + j:
  // -g I at row j, then (M + g D)(:, j) at rows n + ... (the same pattern)
  for (int block = 0; block < 2; ++block) {
    for (int j = 0; j < n; ++j) {
      m_row_indices.push_back(j);
      for (int k = starts[j]; k < starts[j + 1]; ++k) m_row_indices.push_back(n + rows[k]);
      m_column_starts.push_back(static_cast<std::int64_t>(m_row_indices.size()));
    }
  }
}

void FirstOrderNewtonMatrix::evaluate_tangents(const SecondOrderSystem& system, double time,
                                               const Eigen::Ref<const Eigen::VectorXd>& state) {
  m_have_tangents = false;
  m_u = state.head(m_size);
  m_v = state.tail(m_size);
  system.tangents(time, m_u, m_v, m_stiffness, m_damping);
  // the first-order matrix was laid out on the pattern of construction
  if (m_mass.nonZeros() != m_num_mass_entries)
    throw std::logic_error("the pattern of mass() grew (new contact pairs): the KLU solver keeps the pattern it was "
                           "made with; use the reduced solver");
  if (m_stiffness.nonZeros() != m_mass.nonZeros() || m_damping.nonZeros() != m_mass.nonZeros())
    throw std::logic_error("SecondOrderSystem::tangents changed the sparsity pattern of mass()");
  m_have_tangents = true;
}

void FirstOrderNewtonMatrix::write_values(double gamma, double* values) const {
  const int n = m_size;
  const int* starts = m_mass.outerIndexPtr();
  const double* mass = m_mass.valuePtr();
  const double* stiffness = m_stiffness.valuePtr();
  const double* damping = m_damping.valuePtr();
  std::int64_t at = 0;
  for (int j = 0; j < n; ++j) {
    values[at++] = 1.0;
    for (int k = starts[j]; k < starts[j + 1]; ++k) values[at++] = gamma * stiffness[k];
  }
  for (int j = 0; j < n; ++j) {
    values[at++] = -gamma;
    for (int k = starts[j]; k < starts[j + 1]; ++k) values[at++] = mass[k] + gamma * damping[k];
  }
}

void FirstOrderNewtonMatrix::scale_rhs(const Eigen::Ref<const Eigen::VectorXd>& b,
                                       Eigen::Ref<Eigen::VectorXd> rhs) const {
  rhs.head(m_size) = b.head(m_size);
  rhs.tail(m_size).noalias() = m_mass * b.tail(m_size);
}

}  // namespace myofem::solve
