#include "solve/linearised_stiffness.hpp"

#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "solve/symmetric_part.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::solve {

namespace {

/// Below this many DOFs, or for a third of the spectrum or more, the modes
/// come from the dense generalised eigensolver: Lanczos' restarts cost more.
constexpr int dense_modes_limit = 240;

/// A factorised stiffness whose pivots span more than this (smallest over
/// largest) is singular to working precision: rigid motions, whose pivots
/// are roundoff (1e-13 or less of the largest), or negative.
constexpr double singular_pivot_ratio = 1e-11;

/// Spectra's shift-invert operator on the factorisation already made.
class FactorisedShift {
 public:
  using Scalar = double;
  FactorisedShift(const SparseCholesky& factor, Eigen::Index size) : m_factor(factor), m_size(size) {}
  Eigen::Index rows() const { return m_size; }
  Eigen::Index cols() const { return m_size; }
  void set_shift(double) {}  // the factorisation is of K_s - sigma M with Spectra's sigma
  void perform_op(const double* x_in, double* y_out) const {
    m_in = Eigen::Map<const Eigen::VectorXd>(x_in, m_size);
    m_factor.solve_in_place(m_in, m_out);
    Eigen::Map<Eigen::VectorXd>(y_out, m_size) = m_out;
  }

 private:
  const SparseCholesky& m_factor;
  Eigen::Index m_size;
  mutable Eigen::VectorXd m_in, m_out;
};

/// The generalised problem K_s phi = omega^2 M phi in standard symmetric
/// form on the factor of K_s - sigma M = P^T L L^T P: C = L^-1 P M P^T L^-T
/// has the eigenvalues mu = 1 / (omega^2 - sigma), eigenvectors
/// y = L^T P phi. A product with C is the two halves of a solve and one
/// product with M, and Lanczos on it takes Euclidean inner products: in the
/// generalised form each step asked for three to five products with M (1,174
/// for 243 solves on the refined frog, 61% of the eigen-solve).
class FactorisedStandardForm {
 public:
  using Scalar = double;
  FactorisedStandardForm(const SparseCholesky& factor, const SparseMatrix& mass)
      : m_factor(factor), m_mass(mass), m_in(mass.rows()), m_out(mass.rows()), m_mass_out(mass.rows()) {}
  Eigen::Index rows() const { return m_mass.rows(); }
  Eigen::Index cols() const { return m_mass.rows(); }
  void perform_op(const double* x_in, double* y_out) const {
    m_in = Eigen::Map<const Eigen::VectorXd>(x_in, rows());
    m_factor.solve_half_in_place(true, m_in, m_out);
    m_mass_out.noalias() = m_mass * m_out;
    m_factor.solve_half_in_place(false, m_mass_out, m_out);
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) = m_out;
  }
  /// phi = P^T L^-T y, M-normalised
  Eigen::MatrixXd shapes(const Eigen::MatrixXd& y) const {
    Eigen::MatrixXd phi(y.rows(), y.cols());
    Eigen::VectorXd column;
    for (Eigen::Index j = 0; j < y.cols(); ++j) {
      m_factor.solve_half_in_place(true, y.col(j), column);
      phi.col(j) = column / std::sqrt(column.dot(m_mass * column));
    }
    return phi;
  }

 private:
  const SparseCholesky& m_factor;
  const SparseMatrix& m_mass;
  mutable Eigen::VectorXd m_in, m_out, m_mass_out;
};

/// Spectra's B operator, M x, remembering its last product: the Lanczos
/// steps ask for M f twice in a row (its B-norm, then its B-projection on the
/// basis): 685 of 1,859 products on the refined frog's 68 modes.
class RepeatingMassProduct {
 public:
  using Scalar = double;
  explicit RepeatingMassProduct(const SparseMatrix& mass) : m_product(mass), m_last_in(mass.rows()), m_last_out(mass.rows()) {}
  Eigen::Index rows() const { return m_last_in.size(); }
  Eigen::Index cols() const { return m_last_in.size(); }
  void perform_op(const double* x_in, double* y_out) const {
    const Eigen::Index n = m_last_in.size();
    if (m_valid && std::equal(x_in, x_in + n, m_last_in.data())) {
      std::copy_n(m_last_out.data(), n, y_out);
      return;
    }
    std::copy_n(x_in, n, m_last_in.data());
    m_product.perform_op(x_in, m_last_out.data());
    std::copy_n(m_last_out.data(), n, y_out);
    m_valid = true;
  }

 private:
  Spectra::SparseSymMatProd<double> m_product;
  mutable Eigen::VectorXd m_last_in, m_last_out;
  mutable bool m_valid = false;
};

Modes sorted(const Eigen::VectorXd& values, const Eigen::MatrixXd& vectors, int count) {
  std::vector<int> order(static_cast<std::size_t>(values.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  Modes modes;
  modes.eigenvalues.resize(count);
  modes.shapes.resize(vectors.rows(), count);
  for (int i = 0; i < count; ++i) {
    modes.eigenvalues[i] = values[order[static_cast<std::size_t>(i)]];
    modes.shapes.col(i) = vectors.col(order[static_cast<std::size_t>(i)]);
  }
  return modes;
}

}  // namespace

LinearisedStiffness::LinearisedStiffness(const SecondOrderSystem& system, double time,
                                         const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                         const LinearisedStiffness* analysed)
    : m_system(system), m_stiffness(system.mass()), m_damping(system.mass()) {
  if (analysed && analysed->m_stiffness.nonZeros() == m_stiffness.nonZeros()) m_factor.take_analysis(analysed->m_factor);
  linearise(time, displacement, velocity);
}

void LinearisedStiffness::relinearise(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity) {
  linearise(time, displacement, velocity);
}

void LinearisedStiffness::linearise(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity) {
  MYOFEM_PROFILE_SCOPE("reduction.factorization");
  const SecondOrderSystem& system = m_system;
  m_shift = 0.0;
  system.tangents(time, displacement, velocity, m_stiffness, m_damping);
  if (!system.symmetric_tangents()) symmetrize(m_stiffness);
  try {
    m_factor.factorize(m_stiffness);
    if (m_factor.pivot_ratio() > singular_pivot_ratio) return;
  } catch (const SolverError&) {
  }
  // semi-definite (rigid motions) or indefinite: try a little below zero,
  // then further below for a slightly indefinite one (a point pressed on a
  // convex edge of another muscle: the penalty's curvature term)
  const SparseMatrix& mass = system.mass();
  const double scale = m_stiffness.diagonal().sum() / mass.diagonal().sum();
  for (double fraction : {1e-6, 1e-4, 1e-2}) {
    m_shift = -fraction * scale;
    try {
      m_factor.factorize(m_stiffness - m_shift * mass);
      if (m_factor.pivot_ratio() > 0.0) return;
    } catch (const SolverError&) {
    }
  }
  throw SolverError(
      "reduction: the tangent stiffness at the linearisation point is not positive semi-definite (an unstable "
      "state has no modes to keep)");
}

Modes LinearisedStiffness::lowest_modes(int count) const {
  MYOFEM_PROFILE_SCOPE("reduction.eigen");
  const int n = static_cast<int>(m_stiffness.rows());
  if (count < 1 || count > n) throw SolverError("reduction: the mode count must be between 1 and " + std::to_string(n));
  const SparseMatrix& mass = m_system.mass();
  if (n <= dense_modes_limit || 3 * count >= n) {
    const Eigen::MatrixXd stiffness = m_stiffness, dense_mass = mass;
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(stiffness, dense_mass);
    if (dense.info() != Eigen::Success) throw SolverError("reduction: the mass matrix is not positive definite");
    return Modes{dense.eigenvalues().head(count), dense.eigenvectors().leftCols(count)};
  }
  const int ncv = std::min(n, std::max(2 * count + 1, count + 20));
  if (m_factor.is_ll()) {
    FactorisedStandardForm op(m_factor, mass);
    Spectra::SymEigsSolver<FactorisedStandardForm> eigs(op, count, ncv);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestAlge, 1000, 1e-10);
    if (eigs.info() != Spectra::CompInfo::Successful)
      throw SolverError("reduction: the Lanczos iteration for the modes did not converge");
    const Eigen::VectorXd omega2 = m_shift + eigs.eigenvalues().array().inverse();
    return sorted(omega2, op.shapes(eigs.eigenvectors()), count);
  }
  // an LDL^T factor (simplicial): the generalised form, shift-invert
  FactorisedShift op(m_factor, n);
  RepeatingMassProduct mass_op(mass);
  Spectra::SymGEigsShiftSolver<FactorisedShift, RepeatingMassProduct, Spectra::GEigsMode::ShiftInvert>
      eigs(op, mass_op, count, ncv, m_shift);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw SolverError("reduction: the Lanczos iteration for the modes did not converge");
  return sorted(eigs.eigenvalues(), eigs.eigenvectors(), count);
}

Modes LinearisedStiffness::modes_below(double cutoff_omega, int max_count) const {
  const int n = static_cast<int>(m_stiffness.rows());
  const int limit = std::min(max_count, n);
  const double cutoff2 = cutoff_omega * cutoff_omega;
  int count = std::min(limit, 16);
  for (;;) {
    Modes modes = lowest_modes(count);
    const bool beyond = modes.eigenvalues[count - 1] >= cutoff2;
    if (beyond || count == limit) {
      int kept = 0;
      while (kept < count && modes.eigenvalues[kept] < cutoff2) ++kept;
      modes.eigenvalues.conservativeResize(kept);
      modes.shapes.conservativeResize(Eigen::NoChange, kept);
      return modes;
    }
    count = std::min(limit, 2 * count);
  }
}

Eigen::VectorXd LinearisedStiffness::static_response(const Eigen::VectorXd& load) const {
  MYOFEM_PROFILE_SCOPE("reduction.static_response");
  Eigen::VectorXd response;
  m_factor.solve_in_place(load, response);
  return response;
}

}  // namespace myofem::solve
