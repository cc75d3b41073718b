#pragma once
/// @file dense_first_order_jacobian.hpp
/// The Jacobian of the first-order system y = [u; v] (2n entries),
/// \f$ y' = [v;\ M^{-1} f(t, u, v)] \f$, as a dense 2n x 2n matrix from the
/// system's tangents K = -df/du, D = -df/dv:
/// \f[ J = [[0, I], [-M^{-1} K, -M^{-1} D]], \f]
/// for CVODE's dense linear solver on small systems (a reduced model's 2r state).

#include <Eigen/Core>

#include "solve/second_order_system.hpp"
#include "solve/sparse_cholesky.hpp"

namespace myofem::solve {

class DenseFirstOrderJacobian {
 public:
  /// @param[in] system only a reference is kept (it must outlive this)
  explicit DenseFirstOrderJacobian(const SecondOrderSystem& system);

  /// Writes J at (time, state) into `jacobian`, 2n x 2n, column-major.
  /// @param[in] state 2n: u (cm) then v (cm/s)
  /// @param[in] mass_factor the factorised mass()
  void evaluate(double time, const Eigen::Ref<const Eigen::VectorXd>& state, const SparseCholesky& mass_factor,
                double* jacobian);

 private:
  const SecondOrderSystem& m_system;
  int m_size;
  SparseMatrix m_stiffness, m_damping;  // mass()'s pattern
  Eigen::VectorXd m_u, m_v, m_column, m_solved;
};

}  // namespace myofem::solve
