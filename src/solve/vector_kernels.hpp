#pragma once
/// @file vector_kernels.hpp
/// CVODE's vector arithmetic on serial N_Vectors by our own compiled
/// kernels (Eigen, vectorised) in place of the library's.
///
/// Why: Debian 12's libsundials-cvode6 (6.4.1) is built without
/// optimisation (every loop keeps its index and partial sums on the stack),
/// so each N_VLinearSum, N_VWrmsNorm, ... of CVODE's step costs several
/// times what it would compiled; on a small dense system (a reduced model's
/// 2r state) those kernels were a fifth of the integration. The operations
/// are the public N_Vector operation table's, with the serial vector's
/// semantics; the fused N_VLinearCombination and N_VScaleAddMulti (NULL in
/// a serial vector unless enabled) are provided too, one pass each instead
/// of one N_VScale and several N_VLinearSum. Results differ from the
/// library's only by the order of the rounding in sums (N_VWrmsNorm) and
/// in the fused combinations; they are deterministic.
///
/// Internal to myofem::solve (includes SUNDIALS headers).

#include <sundials/sundials_nvector.h>

namespace myofem::solve {

/// Replaces the arithmetic operations of the serial vector `serial` (its
/// ops table; N_VClone copies it to the vectors CVODE makes from it).
/// Throws std::invalid_argument if it is not a serial vector.
void install_vector_kernels(N_Vector serial);

}  // namespace myofem::solve
