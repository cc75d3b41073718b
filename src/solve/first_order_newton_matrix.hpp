#pragma once
/// @file first_order_newton_matrix.hpp
/// The Newton matrix of the first-order system y = [u; v] (2n entries),
/// \f$ y' = [v;\ M^{-1} f(t, u, v)] \f$, as one sparse 2n x 2n matrix for a
/// general sparse LU (CVODE's KLU). With K = -df/du and D = -df/dv,
/// \f$ I - \gamma J = [[I, -\gamma I], [\gamma M^{-1} K, I + \gamma M^{-1} D]] \f$
/// is dense for a consistent mass; its second block row multiplied by M is sparse:
/// \f[ A = \mathrm{diag}(I, M)\,(I - \gamma J) = [[I, -\gamma I], [\gamma K, M + \gamma D]], \f]
/// so \f$ (I - \gamma J) x = b \f$ is solved as \f$ A x = [b_u;\ M b_v] \f$.
/// Compressed sparse column storage, rows sorted within each column.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "solve/second_order_system.hpp"

namespace myofem::solve {

class FirstOrderNewtonMatrix {
 public:
  /// @param[in] mass n x n, compressed; only a reference is kept (it must outlive this)
  explicit FirstOrderNewtonMatrix(const SparseMatrix& mass);

  /// 2n
  int size() const { return 2 * m_size; }
  /// 2n + 2 nnz(M)
  std::int64_t num_nonzeros() const { return static_cast<std::int64_t>(m_row_indices.size()); }
  /// CSC column starts, 2n + 1 entries
  const std::vector<std::int64_t>& column_starts() const { return m_column_starts; }
  /// CSC row indices, num_nonzeros() entries
  const std::vector<std::int64_t>& row_indices() const { return m_row_indices; }

  /// K and D at (time, u, v), kept for the next values() calls.
  /// @param[in] state 2n: u (cm) then v (cm/s)
  void evaluate_tangents(const SecondOrderSystem& system, double time, const Eigen::Ref<const Eigen::VectorXd>& state);
  /// Whether evaluate_tangents() has been called.
  bool has_tangents() const { return m_have_tangents; }

  /// Writes A's values for gamma (s) with the last tangents into `values`
  /// (num_nonzeros() entries, in the order of row_indices()).
  void write_values(double gamma, double* values) const;

  /// rhs = [b_u; M b_v] (2n each; may not alias)
  void scale_rhs(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> rhs) const;

 private:
  const SparseMatrix& m_mass;
  int m_size;
  Eigen::Index m_num_mass_entries;      // nnz(M) at construction: the layout's
  SparseMatrix m_stiffness, m_damping;  // the mass pattern
  Eigen::VectorXd m_u, m_v;
  bool m_have_tangents = false;
  std::vector<std::int64_t> m_column_starts, m_row_indices;
};

}  // namespace myofem::solve
