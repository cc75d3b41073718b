#include "solve/dense_first_order_jacobian.hpp"

namespace myofem::solve {

DenseFirstOrderJacobian::DenseFirstOrderJacobian(const SecondOrderSystem& system)
    : m_system(system), m_size(system.size()), m_stiffness(system.mass()), m_damping(system.mass()),
      m_u(m_size), m_v(m_size), m_column(m_size), m_solved(m_size) {}

void DenseFirstOrderJacobian::evaluate(double time, const Eigen::Ref<const Eigen::VectorXd>& state,
                                       const SparseCholesky& mass_factor, double* jacobian) {
  const int n = m_size;
  m_u = state.head(n);
  m_v = state.tail(n);
  m_system.tangents(time, m_u, m_v, m_stiffness, m_damping);
  Eigen::Map<Eigen::MatrixXd> j(jacobian, 2 * n, 2 * n);
  j.setZero();
  j.topRightCorner(n, n).diagonal().setOnes();
  // column c of -M^-1 K is -M^-1 (K e_c): one mass solve per column
  for (int c = 0; c < n; ++c) {
    m_column = m_stiffness.col(c);
    mass_factor.solve_in_place(m_column, m_solved);
    j.block(n, c, n, 1) = -m_solved;
    m_column = m_damping.col(c);
    mass_factor.solve_in_place(m_column, m_solved);
    j.block(n, n + c, n, 1) = -m_solved;
  }
}

}  // namespace myofem::solve
