#pragma once
/// @file sparse_cholesky.hpp
/// Sparse Cholesky factorisation of symmetric positive definite matrices with
/// CHOLMOD's supernodal LL^T (fastest here from a few thousand DOF up). The
/// symbolic analysis and the permuted matrix CHOLMOD factorises are kept
/// while the sparsity pattern does not change (a refactorisation only gathers
/// the new values), and solves reuse CHOLMOD's workspace (cholmod_solve2): no
/// allocation per solve.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <initializer_list>
#include <memory>

namespace myofem::solve {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class SparseCholesky {
 public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Factorises a (compressed, both triangles stored, only the lower one
  /// read); analyses the pattern on the first call and whenever it changes.
  /// Throws SolverError when a is not positive definite.
  void factorize(const SparseMatrix& a);
  /// One term of factorize_sum: weight * matrix.
  struct Term {
    double weight;
    const SparseMatrix& matrix;
  };
  /// Factorises the sum of the terms (compressed, all of one pattern, both
  /// triangles stored), or with symmetric_part its symmetric part
  /// (A + A^T) / 2 (the pattern must then be symmetric), without forming it:
  /// each entry the factorisation reads is summed, in the terms' order, where
  /// it is gathered. The same factor, bit for bit, as factorize of the sum.
  /// Analyses like factorize; throws SolverError likewise.
  void factorize_sum(std::initializer_list<Term> terms, bool symmetric_part = false);
  /// Takes the analysis of analysed (which has analysed a pattern)
  /// instead of computing the same one again: a matrix of its pattern is then
  /// factorised without an analysis (from 2000 rows one tries two orderings).
  /// The analysis is shared, not copied, and outlives analysed if need be.
  void take_analysis(const SparseCholesky& analysed);
  /// x = a^-1 b for the last factorised a.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// x = a^-1 b into x (resized only when its size differs); b and x must not alias.
  void solve_in_place(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd& x) const;
  /// For an LL^T factorisation (is_ll(); a supernodal one is), a = P^T L L^T P
  /// with CHOLMOD's fill-reducing P: x = L^-1 P b, or with `transposed`
  /// x = P^T L^-T b. The halves of a solve, for the symmetric transform
  /// L^-1 P B P^T L^-T of a generalised eigenproblem. b and x must not alias.
  void solve_half_in_place(bool transposed, const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd& x) const;
  /// Whether the last factorisation is LL^T (supernodal, or simplicial LL^T), not LDL^T.
  bool is_ll() const;
  /// The smallest pivot of the last factorisation over the largest (the
  /// diagonal of D in LDL^T, of L squared in LL^T): a matrix CHOLMOD factorised
  /// but which is singular to working precision (a free body's stiffness:
  /// simplicial LDL^T accepts it) has a ratio near the roundoff, or negative.
  double pivot_ratio() const;
  /// Number of numeric factorisations so far.
  long num_factorizations() const { return m_num_factorizations; }
  /// Whether CHOLMOD chose its supernodal factorisation for the analysed
  /// pattern (simplicial otherwise); false before the first factorisation.
  bool supernodal() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
  long m_num_factorizations = 0;
};

}  // namespace myofem::solve
