#include "solve/modal_analysis.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "solve/sparse_cholesky.hpp"
#include "util/errors.hpp"

namespace myofem::solve {

namespace {

/// Spectra's shift-invert operator y = (K - sigma M)^-1 x, by Cholesky: a
/// negative shift keeps K - sigma M positive definite even for a free body.
class ShiftedCholesky {
 public:
  using Scalar = double;
  ShiftedCholesky(const SparseMatrix& stiffness, const SparseMatrix& mass)
      : m_stiffness(stiffness), m_mass(mass) {}
  Eigen::Index rows() const { return m_stiffness.rows(); }
  Eigen::Index cols() const { return m_stiffness.cols(); }
  void set_shift(double sigma) { m_cholesky.factorize(m_stiffness - sigma * m_mass); }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) =
        m_cholesky.solve(Eigen::Map<const Eigen::VectorXd>(x_in, rows()));
  }

 private:
  const SparseMatrix& m_stiffness;
  const SparseMatrix& m_mass;
  SparseCholesky m_cholesky;
};

}  // namespace

Eigen::VectorXd Modes::frequencies_hz() const {
  return eigenvalues.array().max(0.0).sqrt() / (2.0 * M_PI);
}

Modes lowest_modes(const fem::ElasticBody& body, int count) {
  return lowest_modes(body.stiffness(), body.consistent_mass(), count);
}

Modes lowest_modes(const SparseMatrix& stiffness, const SparseMatrix& mass, int count) {
  const int n = static_cast<int>(stiffness.rows());
  if (count < 1 || count >= n) throw SolverError("modes: count must be between 1 and " + std::to_string(n - 1));

  // shift just below zero, relative to the body's own eigenvalue scale, so the
  // lowest (possibly rigid, zero) modes are the ones nearest the shift
  const double scale = stiffness.diagonal().sum() / mass.diagonal().sum();
  const double sigma = -1e-6 * scale;

  ShiftedCholesky op(stiffness, mass);
  Spectra::SparseSymMatProd<double> mass_op(mass);
  const int ncv = std::min(n, std::max(2 * count + 1, count + 20));
  Spectra::SymGEigsShiftSolver<ShiftedCholesky, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      eigs(op, mass_op, count, ncv, sigma);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw SolverError("modes: the Lanczos iteration did not converge");

  const Eigen::VectorXd values = eigs.eigenvalues();
  const Eigen::MatrixXd vectors = eigs.eigenvectors();
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  Modes modes;
  modes.eigenvalues.resize(count);
  modes.shapes.resize(n, count);
  for (int i = 0; i < count; ++i) {
    modes.eigenvalues[i] = values[order[i]];
    modes.shapes.col(i) = vectors.col(order[i]);
  }
  return modes;
}

}  // namespace myofem::solve
