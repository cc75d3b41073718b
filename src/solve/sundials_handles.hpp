#pragma once
/// @file sundials_handles.hpp
/// Move-only RAII owners of the SUNDIALS C handles myofem uses (context,
/// serial vector, CVODE memory, linear and nonlinear solvers, matrix), their
/// factories, and the one helper that checks SUNDIALS return codes.
///
/// Internal to myofem::solve: this header includes the SUNDIALS headers, so
/// only sources of the solve library include it; public headers keep SUNDIALS
/// behind a pimpl.
///
/// Destruction order matters: CVODE memory refers to the vectors and solvers
/// attached to it, and every object refers to its context. Declare the
/// context first and the CVODE memory last, so members are destroyed in the
/// reverse order (CVODE memory first, context last).

#include <cvode/cvode.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sundials/sundials_nvector.h>

#include <Eigen/Core>

#include <string>
#include <utility>

namespace myofem::solve {

/// Which table names a return code in an error message: CVODE's own flags
/// (CV_*), CVODE's linear solver interface flags (CVLS_*, which reuse the
/// numbers of CV_* flags with other meanings), or none (generic SUNDIALS
/// calls: only the number is shown).
enum class SundialsFlagTable { cvode, cvode_linear_solver, none };

/// Throws SolverError when retval < 0, naming the function, the flag name and
/// the number, e.g. "CVodeSetMaxStep failed: CV_ILL_INPUT (-22)".
/// @param[in] retval the SUNDIALS return code
/// @param[in] function name of the SUNDIALS function that returned it
/// @param[in] table how to name the code
void check_sundials(int retval, const char* function, SundialsFlagTable table = SundialsFlagTable::cvode);

/// The name of a CVODE return flag ("CV_CONV_FAILURE"); owns the string that
/// CVodeGetReturnFlagName mallocs.
std::string cvode_flag_name(long flag);
/// The name of a CVODE linear solver interface flag ("CVLS_ILL_INPUT").
std::string cvode_linear_solver_flag_name(long flag);

/// Owner of one SUNDIALS pointer; Traits::destroy(pointer) frees it.
/// Move-only; a moved-from handle is empty.
template <typename Pointer, typename Traits>
class SundialsHandle {
 public:
  SundialsHandle() = default;
  /// Takes ownership of `pointer` (may be null).
  explicit SundialsHandle(Pointer pointer) noexcept : m_pointer(pointer) {}
  ~SundialsHandle() { reset(); }
  SundialsHandle(SundialsHandle&& other) noexcept : m_pointer(std::exchange(other.m_pointer, nullptr)) {}
  SundialsHandle& operator=(SundialsHandle&& other) noexcept {
    if (this != &other) {
      reset();
      m_pointer = std::exchange(other.m_pointer, nullptr);
    }
    return *this;
  }
  SundialsHandle(const SundialsHandle&) = delete;
  SundialsHandle& operator=(const SundialsHandle&) = delete;

  /// The pointer, still owned by this handle.
  Pointer get() const noexcept { return m_pointer; }
  explicit operator bool() const noexcept { return m_pointer != nullptr; }
  /// Frees the object now (no-op when empty).
  void reset() noexcept {
    if (m_pointer != nullptr) Traits::destroy(m_pointer);
    m_pointer = nullptr;
  }

 private:
  Pointer m_pointer = nullptr;
};

namespace sundials_detail {
struct ContextTraits {
  static void destroy(SUNContext context) noexcept { SUNContext_Free(&context); }
};
struct VectorTraits {
  static void destroy(N_Vector vector) noexcept { N_VDestroy(vector); }
};
struct CvodeTraits {
  static void destroy(void* memory) noexcept { CVodeFree(&memory); }
};
struct MatrixTraits {
  static void destroy(SUNMatrix matrix) noexcept { SUNMatDestroy(matrix); }
};
struct LinearSolverTraits {
  static void destroy(SUNLinearSolver solver) noexcept { SUNLinSolFree(solver); }
};
struct NonlinearSolverTraits {
  static void destroy(SUNNonlinearSolver solver) noexcept { SUNNonlinSolFree(solver); }
};
}  // namespace sundials_detail

using SunContext = SundialsHandle<SUNContext, sundials_detail::ContextTraits>;
using SunVector = SundialsHandle<N_Vector, sundials_detail::VectorTraits>;
/// The opaque CVODE memory block (CVodeCreate / CVodeFree).
using CvodeMemory = SundialsHandle<void*, sundials_detail::CvodeTraits>;
using SunMatrix = SundialsHandle<SUNMatrix, sundials_detail::MatrixTraits>;
/// A linear solver; SUNLinSolFree calls the solver's own `free` operation.
using SunLinearSolver = SundialsHandle<SUNLinearSolver, sundials_detail::LinearSolverTraits>;
using SunNonlinearSolver = SundialsHandle<SUNNonlinearSolver, sundials_detail::NonlinearSolverTraits>;

// factories: each throws SolverError naming the SUNDIALS function when it fails

SunContext make_context();
/// A serial vector of `length` entries, uninitialised.
SunVector make_serial_vector(long length, SUNContext context);
/// @param[in] multistep_method CV_BDF or CV_ADAMS
CvodeMemory make_cvode_memory(int multistep_method, SUNContext context);
/// A rows x columns dense matrix, column-major.
SunMatrix make_dense_matrix(long rows, long columns, SUNContext context);
/// SUNDIALS' dense LU solver for `matrix` (which must outlive it).
SunLinearSolver make_dense_linear_solver(N_Vector like, SUNMatrix matrix, SUNContext context);
/// A rows x columns compressed-sparse-column matrix with room for num_nonzeros entries.
SunMatrix make_sparse_matrix(long rows, long columns, long num_nonzeros, SUNContext context);
/// SUNDIALS' KLU sparse LU solver for the CSC `matrix` (which must outlive it).
SunLinearSolver make_klu_linear_solver(N_Vector like, SUNMatrix matrix, SUNContext context);
/// SUNDIALS' fixed-point (functional) iteration with `acceleration_vectors`
/// Anderson vectors (0 = plain fixed point).
SunNonlinearSolver make_fixed_point_solver(N_Vector like, int acceleration_vectors, SUNContext context);
/// An empty matrix (SUNMatNewEmpty) whose ops the caller fills; its
/// `destroy` op must call SUNMatFreeEmpty.
SunMatrix make_empty_matrix(SUNContext context);
/// An empty linear solver (SUNLinSolNewEmpty) whose ops the caller fills;
/// its `free` op must release only what the caller put in `content`.
SunLinearSolver make_empty_linear_solver(SUNContext context);

/// The entries of a serial vector, viewed without copying.
Eigen::Map<Eigen::VectorXd> serial_view(N_Vector vector);

}  // namespace myofem::solve
