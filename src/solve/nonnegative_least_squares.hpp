#pragma once
/// @file nonnegative_least_squares.hpp
/// min ||A x - b|| subject to x >= 0, by Lawson and Hanson's active-set
/// method ("Solving Least Squares Problems", 1974, ch. 23): columns join the
/// passive set one at a time, the one whose gradient A^T (b - A x) is
/// largest, and leave it when the unconstrained solution on it would make
/// them negative. Stopped early at a relative residual it gives sparse
/// solutions: what an element cubature fit needs (An, Kim & James 2008;
/// Farhat et al. 2014's ECSW use it so), since each column kept is an
/// element evaluated at run time. Eigen 3.4 has no NNLS (only its
/// unsupported modules do), hence this one.
///
/// The least-squares solves on the passive set use the normal equations,
/// their Cholesky factor grown a column at a time (O(p^2) a step, p the
/// passive columns) and refactored only when columns leave. A column that
/// is (to 1e-10 of its norm) in the span of the passive ones does not join.
///
/// The full gradient streams all of A, which for a cubature fit (thousands
/// of rows and columns) is far larger than the cache: with one per join it
/// was 87% of the fit. Between full passes only a screen of the columns
/// whose gradient was largest at the last pass is recomputed, and its
/// largest joins while it is no smaller than the largest gradient left
/// outside the screen then (a heuristic: the order of joins may differ
/// from Lawson and Hanson's). It ends only on a full pass, or on the true
/// residual, so the KKT conditions and the tolerance hold as before.

#include <Eigen/Core>

namespace myofem::solve {

struct NonnegativeLeastSquares {
  Eigen::VectorXd x;           ///< n, >= 0, zero outside the passive set
  double residual_norm = 0.0;  ///< ||A x - b||
  int iterations = 0;          ///< columns that joined the passive set
  int gradient_passes = 0;     ///< full gradients A^T r (each streams A)
  /// The residual met the tolerance, or (tolerance 0) the KKT conditions
  /// hold: A^T (b - A x) <= 0 where x = 0 and ~ 0 where x > 0.
  bool converged = false;
};

/// @param[in] a m x n
/// @param[in] b m
/// @param[in] relative_tolerance stop once ||A x - b|| <= it ||b|| (0: the exact minimiser)
/// @param[in] max_iterations columns that may join, in all (< 0: 3 n)
/// @param[in] screened_columns the columns whose gradient is recomputed between full passes (< 0: n / 16; 0: none)
/// @throws std::invalid_argument when the sizes do not match
NonnegativeLeastSquares nonnegative_least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                                  double relative_tolerance = 0.0, int max_iterations = -1,
                                                  int screened_columns = -1);

}  // namespace myofem::solve
