#pragma once
/// @file projected_system.hpp
/// The Galerkin projection of a SecondOrderSystem onto a basis: with
/// \f$ u = \Phi q \f$, \f$ \Phi \f$ (n x r) M-orthonormal,
/// \f[ \ddot q = \Phi^T f(t, \Phi q, \Phi \dot q) \f]
/// (the reduced mass \f$ \Phi^T M \Phi \f$ is I). The full force is
/// evaluated at \f$ u = \Phi q \f$ and projected; its tangents are
/// \f$ \Phi^T K \Phi \f$ and \f$ \Phi^T D \Phi \f$ from the full sparse
/// tangents. With a LinearForceSplit of the full force, its linear part is
/// projected once (r x r) and only the remainder is evaluated per call, so
/// the cost per call is the remainder's plus the two projections (O(n r)).
///
/// It is itself a SecondOrderSystem of size r (its mass and tangents are
/// dense r x r, stored as sparse matrices with every entry), so the
/// integrators, Newton and the modes run on it unchanged; CVODE's dense
/// linear solver (IntegratorOptions::LinearSolver::dense_tangents) suits it.

#include <Eigen/Core>

#include <vector>

#include "solve/growing_projection.hpp"
#include "solve/linear_force_split.hpp"
#include "solve/reduced_cubature.hpp"
#include "solve/second_order_system.hpp"

namespace myofem::solve {

/// A LinearForceSplit's linear part on a basis: \f$ \Phi^T K_0 \Phi \f$,
/// \f$ \Phi^T C_0 \Phi \f$ (r x r) and \f$ \Phi^T f_0 \f$ (r).
struct ProjectedLinearPart {
  Eigen::MatrixXd stiffness, damping;
  Eigen::VectorXd constant_force;
};

class ProjectedSystem : public SecondOrderSystem {
 public:
  /// @param[in] full the equations (reference kept: it must outlive this)
  /// @param[in] basis n x r, M-orthonormal for full.mass() (checked to 1e-8)
  /// @param[in] split a split of full's force, or null (reference kept)
  /// @param[in,out] projections if not null and of `split`'s matrices, its
  ///            linear part is projected through them (only the columns the
  ///            basis gained since their last use are multiplied)
  /// @throws std::invalid_argument for a basis of the wrong size, no columns, or not M-orthonormal
  /// @param[in] mass_basis if not null, M Phi (n x r, as an MOrthonormalSet keeps it): the
  ///            M-orthonormality check then skips its sparse product with M
  /// @param[in] linear if not null (with `split`): the split's linear part as projected before, taken as it
  ///            is (a basis kept across runs: the numbers of the run that built it, where a fresh
  ///            projection would round otherwise); sizes checked
  ProjectedSystem(const SecondOrderSystem& full, Eigen::MatrixXd basis, const LinearForceSplit* split = nullptr,
                  SplitProjections* projections = nullptr, const Eigen::MatrixXd* mass_basis = nullptr,
                  const ProjectedLinearPart* linear = nullptr);

  int size() const override { return static_cast<int>(m_basis.cols()); }
  /// I, r x r, every entry stored.
  const SparseMatrix& mass() const override { return m_mass; }
  /// \f$ \Phi^T f(t, \Phi q, \Phi \dot q) \f$.
  void force(double time, const Eigen::VectorXd& coordinates, const Eigen::VectorXd& rates,
             Eigen::VectorXd& force) const override;
  /// \f$ \Phi^T K \Phi \f$ and \f$ \Phi^T D \Phi \f$ into matrices of mass()'s pattern.
  void tangents(double time, const Eigen::VectorXd& coordinates, const Eigen::VectorXd& rates,
                SparseMatrix& stiffness, SparseMatrix& damping) const override;
  bool symmetric_tangents() const override { return m_full.symmetric_tangents(); }

  /// The same tangents as dense r x r matrices.
  void dense_tangents(double time, const Eigen::VectorXd& coordinates, const Eigen::VectorXd& rates,
                      Eigen::MatrixXd& stiffness, Eigen::MatrixXd& damping) const;

  /// Adds the constant damping force -D_a q' (r x r, dyne s/cm in the
  /// reduced coordinates) to the projection; see critical_damping_above().
  void set_added_damping(Eigen::MatrixXd damping);
  const Eigen::MatrixXd& added_damping() const { return m_added_damping; }

  /// With `static_only`, tangents() and dense_tangents() leave the damping
  /// zero instead of projecting it: a static solve reads only the stiffness,
  /// and the damping's projection costs as much (the remainder's two
  /// matrices share their pattern).
  void set_static_only(bool static_only) { m_static_only = static_only; }

  /// Evaluates the split's remainder by this cubature of it (on this basis)
  /// instead of on the whole mesh at u = Phi q; null: exactly. Kept by
  /// reference (must outlive this). Needs the split.
  /// @throws std::invalid_argument without a split
  void set_cubature(const ReducedCubature* cubature);
  const ReducedCubature* cubature() const { return m_cubature; }

  const SecondOrderSystem& full() const { return m_full; }
  /// \f$ \Phi \f$, n x r.
  const Eigen::MatrixXd& basis() const { return m_basis; }
  bool uses_split() const { return m_split != nullptr; }
  /// The split's linear part on the basis (empty without a split).
  ProjectedLinearPart linear_part() const { return {m_linear_stiffness, m_linear_damping, m_constant_force}; }
  /// u = \Phi q, n.
  Eigen::VectorXd expand(const Eigen::VectorXd& coordinates) const { return m_basis * coordinates; }
  /// The coordinates of the M-orthogonal projection of u onto the basis, \f$ \Phi^T M u \f$, r.
  Eigen::VectorXd coordinates_of(const Eigen::VectorXd& displacement) const;

 private:
  const SecondOrderSystem& m_full;
  Eigen::MatrixXd m_basis;
  const LinearForceSplit* m_split;
  const ReducedCubature* m_cubature = nullptr;
  bool m_static_only = false;
  SparseMatrix m_mass;
  // the split's linear part, projected: r x r and r
  Eigen::MatrixXd m_linear_stiffness, m_linear_damping;
  Eigen::MatrixXd m_added_damping;  // r x r or empty
  Eigen::VectorXd m_constant_force;
  /// Phi^T A Phi of a full tangent A: A Phi into a kept buffer, then only
  /// the rows A has entries in meet Phi^T (the fibers and tendons of the
  /// split's remainder touch some of the nodes).
  class TangentProjection {
   public:
    void project(const SparseMatrix& matrix, const Eigen::MatrixXd& basis, Eigen::MatrixXd& out);

   private:
    Eigen::Index m_pattern_size = -1;
    std::vector<int> m_rows;      // the rows A has entries in, ascending
    std::vector<int> m_row_slot;  // n: a row's index in m_rows, or -1
    Eigen::MatrixXd m_basis_rows;  // Phi's rows m_rows
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m_basis_by_rows, m_product_rows;
  };
  // scratch
  mutable TangentProjection m_stiffness_projection, m_damping_projection;
  mutable Eigen::VectorXd m_u, m_v, m_f;
  mutable SparseMatrix m_full_stiffness, m_full_damping;
  mutable Eigen::MatrixXd m_dense_stiffness, m_dense_damping;
};

/// The damping that makes each mode of the reduced model linearised at
/// (time, q, q') with a frequency above `cutoff_omega` at least critically
/// damped: for each eigenpair (omega_i^2, psi_i) of the symmetric part of
/// its stiffness (its mass is I), (2 omega_i - psi_i^T D psi_i) psi_i psi_i^T
/// where positive. Such a mode then follows its load quasi-statically
/// (within about 1 / omega_i) instead of ringing, and its static response is
/// unchanged. Returns r x r; `num_damped` counts the modes it damps.
Eigen::MatrixXd critical_damping_above(const ProjectedSystem& system, double time, const Eigen::VectorXd& coordinates,
                                       const Eigen::VectorXd& rates, double cutoff_omega, int* num_damped = nullptr);

}  // namespace myofem::solve
