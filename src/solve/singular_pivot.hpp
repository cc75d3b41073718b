#pragma once
/// @file singular_pivot.hpp
/// How the factorisations tell a singular matrix from an ill-conditioned
/// one: by the smallest pivot against the scale of the row or column it
/// eliminates. A free body factorises "successfully" through round-off
/// (CHOLMOD and Eigen stop only at an exact zero or a negative pivot) and
/// its solution is round-off amplified 1e14 times, so every factorisation
/// here checks its pivots.

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <string>

namespace myofem::solve {

/// A pivot this small a fraction of its row's (column's) scale means the
/// matrix is singular: elimination cancelled all but round-off of it. A free
/// body's rigid motions leave 1e-17..1e-14 there (the free frog's K, the
/// shipped scenes' tangents at rest, where no slack tendon holds them yet);
/// measured on the shipped scenes, a regular static tangent keeps 2e-3 and
/// more, CVODE's Newton matrices 0.03 and more.
inline constexpr double singular_pivot_ratio = 1e-11;

using SparseLUSolver = Eigen::SparseLU<Eigen::SparseMatrix<double, Eigen::ColMajor, int>, Eigen::COLAMDOrdering<int>>;

/// The smallest |U_jj| of a factorised sparse LU over the largest |entry| of
/// the column of `a` it eliminates (1 for an empty column).
double smallest_relative_pivot(const SparseLUSolver& lu, const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& a);

/// Whether a factorised lu of a is usable: it succeeded and no pivot is
/// below singular_pivot_ratio.
bool is_regular(const SparseLUSolver& lu, const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& a);

/// Throws SolverError naming the pivot when `ratio` (a pivot against its
/// diagonal entry, at `row`) is at most singular_pivot_ratio.
void require_regular_pivot(double ratio, long row);

}  // namespace myofem::solve
