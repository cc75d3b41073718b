#pragma once
/// @file symmetric_part.hpp
/// The symmetric part (A + A^T) / 2 of a sparse matrix, in place where its
/// pattern is symmetric (a tangent in the mass matrix's pattern): one pass
/// over the values through the index of each entry's mirror, instead of a
/// transposed copy and a sparse sum (two allocations and copies of the
/// whole matrix: 18% of the refined frog's basis build, whose equilibrium
/// symmetrises 26 tangents of 4,515 DOFs).

#include "solve/second_order_system.hpp"

namespace myofem::solve {

/// Replaces `matrix` (square) by its symmetric part. A compressed matrix with
/// a symmetric pattern and sorted indices keeps its pattern (only its values
/// change); any other is rebuilt by (A + A^T) / 2.
void symmetrize(SparseMatrix& matrix);

}  // namespace myofem::solve
