#include "solve/reduced_newton_solver.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "solve/shared_pattern_product.hpp"
#include "solve/sundials_handles.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::solve {

namespace {

// CVODE's own heuristics for refreshing the Newton matrix (MSBP, CVLS_MSBJ and
// DGMAX_LSETUP in cvode.c / cvode_ls.c). CVODE 6.4 never calls the setup of a
// matrix-embedded linear solver (cvLsInitialize sets lsetup to NULL), so the
// reduced solver applies them itself.
constexpr long default_steps_between_setups = 20;
constexpr long default_steps_between_tangents = 51;
constexpr double default_gamma_change = 0.3;

// the symmetric part is taken entry by entry with its transpose
void check_symmetric_pattern(const SparseMatrix& a) {
  for (int col = 0; col < a.outerSize(); ++col)
    for (Eigen::Index k = a.outerIndexPtr()[col]; k < a.outerIndexPtr()[col + 1]; ++k) {
      const int row = a.innerIndexPtr()[k];
      const int* begin = a.innerIndexPtr() + a.outerIndexPtr()[row];
      const int* end = a.innerIndexPtr() + a.outerIndexPtr()[row + 1];
      if (!std::binary_search(begin, end, col))
        throw std::invalid_argument("CvodeIntegrator: the mass matrix pattern is not symmetric");
    }
}

// a sparse matrix as a dense one: where every entry is stored (a reduced
// model's tangents), its column-major values are the dense matrix already
void copy_to_dense(const SparseMatrix& sparse, Eigen::MatrixXd& dense) {
  dense.resize(sparse.rows(), sparse.cols());
  if (sparse.isCompressed() && sparse.nonZeros() == sparse.rows() * sparse.cols())
    dense = Eigen::Map<const Eigen::MatrixXd>(sparse.valuePtr(), sparse.rows(), sparse.cols());
  else
    dense = Eigen::MatrixXd(sparse);
}

bool is_identity(const Eigen::MatrixXd& matrix) { return matrix == Eigen::MatrixXd::Identity(matrix.rows(), matrix.cols()); }

}  // namespace

ReducedNewtonSolver::ReducedNewtonSolver(const SecondOrderSystem& system, const SparseMatrix& mass,
                                         const SparseCholesky& mass_cholesky, const IntegratorOptions& options)
    : m_system(system), m_mass(mass), m_size(system.size()), m_stiffness(mass), m_damping(mass),
      m_symmetrize(!system.symmetric_tangents() &&
                   options.newton_matrix == IntegratorOptions::NewtonMatrix::symmetric),
      m_use_lu(!system.symmetric_tangents() && !m_symmetrize),
      m_dense(options.linear_solver == IntegratorOptions::LinearSolver::dense_reduced), m_u(m_size), m_v(m_size),
      m_rhs(m_size), m_x_v(m_size) {
  if (!mass.isCompressed()) throw std::invalid_argument("CvodeIntegrator: the mass matrix must be compressed");
  m_steps_between_setups = options.max_steps_between_setups > 0 ? options.max_steps_between_setups
                                                                 : default_steps_between_setups;
  m_steps_between_tangents = options.max_steps_between_jacobians > 0 ? options.max_steps_between_jacobians
                                                                     : default_steps_between_tangents;
  m_gamma_change = options.max_gamma_change > 0.0 ? options.max_gamma_change : default_gamma_change;
  if (m_symmetrize) check_symmetric_pattern(mass);
  if (!m_use_lu && !m_dense) m_cholesky.take_analysis(mass_cholesky);
  if (m_dense) {
    copy_to_dense(mass, m_dense_mass);
    m_identity_mass = is_identity(m_dense_mass);
    m_dense_matrix.resize(m_size, m_size);
  }
}

void ReducedNewtonSolver::restart() {
  m_have_factorization = false;
  m_have_tangents = false;
  m_steps_at_setup = m_steps_at_tangents = m_conv_fails_at_setup = m_error_fails_at_setup = 0;
}

void ReducedNewtonSolver::update(void* cvode_memory, double gamma) {
  long steps = 0, conv_fails = 0, error_fails = 0;
  check_sundials(CVodeGetNumSteps(cvode_memory, &steps), "CVodeGetNumSteps");
  check_sundials(CVodeGetNumNonlinSolvConvFails(cvode_memory, &conv_fails), "CVodeGetNumNonlinSolvConvFails");
  check_sundials(CVodeGetNumErrTestFails(cvode_memory, &error_fails), "CVodeGetNumErrTestFails");
  // a convergence failure may come from stale tangents: CVODE re-evaluates J then
  const bool new_tangents = !m_have_tangents || conv_fails > m_conv_fails_at_setup ||
                            steps >= m_steps_at_tangents + m_steps_between_tangents;
  const bool new_matrix = new_tangents || !m_have_factorization || error_fails > m_error_fails_at_setup ||
                          steps >= m_steps_at_setup + m_steps_between_setups ||
                          std::abs(gamma / m_gamma - 1.0) > m_gamma_change;
  if (!new_matrix) return;
  if (new_tangents) {
    double time = 0.0;
    N_Vector state = nullptr;
    check_sundials(CVodeGetCurrentTime(cvode_memory, &time), "CVodeGetCurrentTime");
    check_sundials(CVodeGetCurrentState(cvode_memory, &state), "CVodeGetCurrentState");
    evaluate_tangents(time, serial_view(state));
    m_steps_at_tangents = steps;
  }
  factorize(gamma);
  m_steps_at_setup = steps;
  m_conv_fails_at_setup = conv_fails;
  m_error_fails_at_setup = error_fails;
}

void ReducedNewtonSolver::solve(const Eigen::Map<Eigen::VectorXd>& b, double gamma, Eigen::Map<Eigen::VectorXd>& x) {
  MYOFEM_PROFILE_SCOPE("solve.linear_solve");
  const auto b_u = b.head(m_size);
  const auto b_v = b.tail(m_size);
  // (M + g D + g^2 K) x_v = M b_v - g K b_u
  if (m_dense) {
    if (m_identity_mass)
      m_x_v = b_v;
    else
      m_x_v.noalias() = m_dense_mass * b_v;
    m_x_v.noalias() -= m_gamma * (m_dense_stiffness * b_u);
    if (m_use_lu)
      m_x_v = m_dense_lu.solve(m_x_v);
    else
      m_dense_cholesky.solveInPlace(m_x_v);
    x.head(m_size) = b_u + m_gamma * m_x_v;
    x.tail(m_size) = m_x_v;
    if (gamma != m_gamma) x *= 2.0 / (1.0 + gamma / m_gamma);
    return;
  }
  m_rhs.setZero();
  add_shared_pattern_product(m_mass, b_v, 1.0, m_stiffness, b_u, -m_gamma, m_rhs);
  if (m_use_lu)
    m_x_v = m_lu.solve(m_rhs);
  else
    m_cholesky.solve_in_place(m_rhs, m_x_v);
  // x_u = b_u + g x_v (reads b_u before writing x_u, entry by entry)
  x.head(m_size) = b_u + m_gamma * m_x_v;
  x.tail(m_size) = m_x_v;
  if (gamma != m_gamma) x *= 2.0 / (1.0 + gamma / m_gamma);
}

void ReducedNewtonSolver::evaluate_tangents(double time, const Eigen::Map<Eigen::VectorXd>& state) {
  MYOFEM_PROFILE_SCOPE("solve.jacobian");
  m_have_tangents = false;
  m_u = state.head(m_size);
  m_v = state.tail(m_size);
  m_system.tangents(time, m_u, m_v, m_stiffness, m_damping);
  ++m_num_tangent_evaluations;
  // the contract: tangents keep mass()'s pattern (values refilled in place)
  if (m_stiffness.nonZeros() != m_mass.nonZeros() || m_damping.nonZeros() != m_mass.nonZeros() ||
      !m_stiffness.isCompressed() || !m_damping.isCompressed())
    throw std::logic_error("SecondOrderSystem::tangents changed the sparsity pattern of mass()");
  assert(std::memcmp(m_stiffness.innerIndexPtr(), m_mass.innerIndexPtr(), sizeof(int) * m_mass.nonZeros()) == 0);
  assert(std::memcmp(m_damping.innerIndexPtr(), m_mass.innerIndexPtr(), sizeof(int) * m_mass.nonZeros()) == 0);
  if (m_dense) {
    copy_to_dense(m_stiffness, m_dense_stiffness);
    copy_to_dense(m_damping, m_dense_damping);
  }
  m_have_tangents = true;
}

void ReducedNewtonSolver::factorize(double gamma) {
  MYOFEM_PROFILE_SCOPE("solve.factorization");
  m_have_factorization = false;
  const double gamma2 = gamma * gamma;
  ++m_num_setups;

  if (m_dense) {
    factorize_dense(gamma);
    return;
  }
  if (!m_use_lu) {
    try {
      ++m_num_factorizations;
      m_cholesky.factorize_sum({{1.0, m_mass}, {gamma, m_damping}, {gamma2, m_stiffness}}, m_symmetrize);
      m_gamma = gamma;
      m_have_factorization = true;
      return;
    } catch (const SolverError&) {
      // not positive definite (e.g. buckling, tangents flagged symmetric but
      // indefinite): sparse LU from now on, on the exact matrix
      m_use_lu = true;
    }
  }
  // A = M + g D + g^2 K, entry by entry in the shared pattern
  if (m_newton_matrix.nonZeros() != m_mass.nonZeros()) {  // the first time, or mass()'s pattern grew
    m_newton_matrix = m_mass;
    m_lu_analysed = false;
  }
  const Eigen::Index num_values = m_mass.nonZeros();
  const double* mass = m_mass.valuePtr();
  const double* damping = m_damping.valuePtr();
  const double* stiffness = m_stiffness.valuePtr();
  double* newton = m_newton_matrix.valuePtr();
  for (Eigen::Index i = 0; i < num_values; ++i) newton[i] = mass[i] + gamma * damping[i] + gamma2 * stiffness[i];
  if (!m_lu_analysed) {
    m_lu.analyzePattern(m_newton_matrix);
    m_lu_analysed = true;
  }
  ++m_num_factorizations;
  m_lu.factorize(m_newton_matrix);
  if (m_lu.info() != Eigen::Success)
    throw SolverError("the Newton matrix M + gamma D + gamma^2 K is singular (sparse LU: " +
                      m_lu.lastErrorMessage() + ")");
  m_gamma = gamma;
  m_have_factorization = true;
}

void ReducedNewtonSolver::factorize_dense(double gamma) {
  ++m_num_factorizations;
  const double gamma2 = gamma * gamma;
  const Eigen::Index n = m_size;
  if (!m_use_lu) {
    // the lower triangle, all the Cholesky reads: of A itself, or of its
    // symmetric part (A + A^T) / 2, in one pass without a transposed copy
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index i = j; i < n; ++i) {
        const double mass = m_dense_mass(i, j);
        double damping = m_dense_damping(i, j), stiffness = m_dense_stiffness(i, j);
        if (m_symmetrize) {
          damping = 0.5 * (damping + m_dense_damping(j, i));
          stiffness = 0.5 * (stiffness + m_dense_stiffness(j, i));
        }
        m_dense_matrix(i, j) = (m_symmetrize ? 0.5 * (mass + m_dense_mass(j, i)) : mass) + gamma * damping +
                               gamma2 * stiffness;
      }
    m_dense_cholesky.compute(m_dense_matrix);
    if (m_dense_cholesky.info() == Eigen::Success) {
      m_gamma = gamma;
      m_have_factorization = true;
      return;
    }
    m_use_lu = true;  // not positive definite: LU of the exact matrix from now on
    m_symmetrize = false;
  }
  m_dense_matrix = m_dense_mass + gamma * m_dense_damping + gamma2 * m_dense_stiffness;
  m_dense_lu.compute(m_dense_matrix);
  if (!(std::abs(m_dense_lu.determinant()) > 0.0) || !std::isfinite(m_dense_lu.determinant()))
    throw SolverError("the Newton matrix M + gamma D + gamma^2 K is singular (dense LU)");
  m_gamma = gamma;
  m_have_factorization = true;
}

}  // namespace myofem::solve
