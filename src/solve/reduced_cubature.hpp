#pragma once
/// @file reduced_cubature.hpp
/// Element cubature of a projected remainder (An, Kim & James 2008,
/// "Optimizing cubature for efficient integration of subspace deformations";
/// the energy-conserving sampling and weighting of Farhat et al. 2014): the
/// projection of an ElementRemainder,
/// \f[ \Phi^T g(\Phi q, \Phi \dot q) = \sum_e \Phi_e^T g_e(\Phi_e q, \Phi_e \dot q), \f]
/// is replaced by a weighted sum over a few elements E,
/// \f[ \sum_{e \in E} w_e \Phi_e^T g_e, \qquad
///     K \approx \sum_{e \in E} w_e \Phi_e^T K_e \Phi_e, \f]
/// so a call costs the kept elements and their rows of \f$ \Phi \f$, not the
/// mesh. The weights are fitted once (fit_cubature) to reduced forces at
/// sample states, by nonnegative least squares to a relative tolerance; the
/// tangent is the exact derivative of the cubature force (same weights).

#include <Eigen/Core>

#include <vector>

#include "solve/element_remainder.hpp"

namespace myofem::solve {

/// Elements and their weights (> 0); exact elements are in it with weight 1.
struct CubatureRule {
  std::vector<int> elements;
  std::vector<double> weights;
};

/// A state of the reduced model at which the fit matches the reduced forces.
struct CubatureSample {
  const ElementRemainder* remainder = nullptr;  ///< the elements to evaluate (e.g. at another activation); same numbering
  double time = 0.0;
  Eigen::VectorXd coordinates, rates;  ///< q, q', r
};

struct CubatureFit {
  CubatureRule rule;
  int num_candidates = 0;       ///< elements that were not exact
  int num_kept = 0;             ///< of them, with a weight
  int num_exact = 0;
  double relative_error = 0.0;  ///< ||A w - b|| / ||b|| on the samples (each sample's reduced force scaled to 1)
  int num_samples = 0;          ///< samples with a nonzero reduced force
  int num_unphysical = 0;       ///< samples left out: an element inverted there
};

/// Fits the weights: for each sample s, the non-exact elements' projected
/// forces G_e^s = Phi_e^T g_e (r each) form the columns of A (every sample
/// scaled by 1 / ||sum_e G_e^s||, so each counts alike), b = A 1 (every
/// element at weight 1: the exact projection), and w >= 0 minimises
/// ||A w - b|| until it is under `tolerance` ||b|| (Lawson-Hanson, stopped
/// early: sparse w).
/// @throws std::invalid_argument for a sample of the wrong size or no remainder
CubatureFit fit_cubature(const ElementRemainder& remainder, const Eigen::MatrixXd& basis,
                         const std::vector<CubatureSample>& samples, double tolerance);

/// The every-element rule: each at weight 1 (the exact projection; for tests).
CubatureRule every_element(const ElementRemainder& remainder);

class ReducedCubature {
 public:
  /// @param[in] remainder kept by reference (must outlive this)
  /// @param[in] basis Phi, n x r: only the rule's elements' rows are kept
  ReducedCubature(const ElementRemainder& remainder, const Eigen::MatrixXd& basis, CubatureRule rule);

  const CubatureRule& rule() const { return m_rule; }
  /// The distinct DOFs the rule's elements touch.
  int num_rows() const { return static_cast<int>(m_basis_rows.rows()) - 1; }

  /// force += sum_e w_e Phi_e^T g_e(t, Phi_e q, Phi_e q'), r.
  void add_force(double time, const Eigen::VectorXd& coordinates, const Eigen::VectorXd& rates,
                 Eigen::VectorXd& force) const;
  /// sum_e w_e Phi_e^T K_e Phi_e and the same of D_e, r x r (overwritten).
  void tangents(double time, const Eigen::VectorXd& coordinates, const Eigen::VectorXd& rates,
                Eigen::MatrixXd& stiffness, Eigen::MatrixXd& damping) const;

 private:
  /// u_e, v_e of kept element k from m_u, m_v.
  void gather(std::size_t k) const;

  const ElementRemainder& m_remainder;
  CubatureRule m_rule;
  /// Phi's rows at the DOFs the rule touches, then a zero row (fixed DOFs)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m_basis_rows;
  std::vector<std::vector<int>> m_local;   // per kept element: its DOFs' rows in m_basis_rows
  // scratch
  mutable Eigen::VectorXd m_u, m_v, m_f, m_ue, m_ve, m_fe;
  mutable Eigen::MatrixXd m_ke, m_de;
  mutable Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m_k_rows, m_d_rows, m_element_rows;
};

}  // namespace myofem::solve
