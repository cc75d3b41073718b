#include "solve/linearised_modes.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <tuple>

#include "solve/modal_analysis.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::solve {

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

/// A mode's damped counterpart from the eigenvalues paired with it.
DampedMode damped_mode(const std::vector<std::complex<double>>& roots) {
  DampedMode mode{not_a_number, not_a_number, not_a_number};
  if (roots.size() == 1) {
    // a conjugate pair (or a lone real root: zeta = +-1 by the same formula)
    const double magnitude = std::abs(roots[0]);
    mode.natural_omega = magnitude;
    mode.damped_omega = roots[0].imag();
    mode.damping_ratio = magnitude > 0.0 ? -roots[0].real() / magnitude : not_a_number;
  } else if (roots.size() == 2) {
    // overdamped: lambda^2 + 2 zeta omega lambda + omega^2 has these real roots
    const double product = roots[0].real() * roots[1].real();
    if (product >= 0.0) {
      mode.natural_omega = std::sqrt(product);
      mode.damped_omega = 0.0;
      mode.damping_ratio = -(roots[0].real() + roots[1].real()) / (2.0 * mode.natural_omega);
    }
  }
  return mode;
}

bool is_symmetric(const Eigen::MatrixXd& a) {
  return (a - a.transpose()).norm() <= 1e-13 * a.norm();
}

/// One Newton-like refinement of an eigenvalue of a symmetric quadratic
/// problem: with psi its eigenvector, the root nearest lambda of
/// (psi^T M psi) l^2 + (psi^T D psi) l + psi^T K psi = 0 (a two-sided Rayleigh
/// quotient: symmetric matrices have the transposed right eigenvector as left
/// one), so its error is the square of psi's. The companion matrix alone
/// loses the low modes' digits when the spectrum spans many decades.
std::complex<double> refined_eigenvalue(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                                        const Eigen::MatrixXd& stiffness, const Eigen::VectorXcd& psi,
                                        std::complex<double> lambda) {
  const std::complex<double> a = psi.transpose() * (mass * psi);
  const std::complex<double> b = psi.transpose() * (damping * psi);
  const std::complex<double> c = psi.transpose() * (stiffness * psi);
  if (std::abs(a) == 0.0) return lambda;
  const std::complex<double> root = std::sqrt(b * b - 4.0 * a * c);
  const std::complex<double> r1 = (-b + root) / (2.0 * a), r2 = (-b - root) / (2.0 * a);
  const std::complex<double> nearest = std::abs(r1 - lambda) < std::abs(r2 - lambda) ? r1 : r2;
  // a correction larger than the companion's roundoff means psi mixes nearly
  // equal eigenvalues' vectors: its quotient would average them
  if (std::abs(nearest - lambda) > 1e-5 * std::abs(lambda)) return lambda;
  // keep real roots real and the conjugate pair's upper half: the bookkeeping relies on it
  if (lambda.imag() == 0.0) return {nearest.real(), 0.0};
  return {nearest.real(), std::abs(nearest.imag())};
}

/// Too large for the dense solver: shift-invert Lanczos on the symmetric part of K.
LinearisedModes sparse_undamped_modes(const SparseMatrix& stiffness, const SparseMatrix& mass, int count) {
  const SparseMatrix transpose = stiffness.transpose();
  LinearisedModes result;
  const double norm = stiffness.norm();
  result.stiffness_asymmetry = norm > 0.0 ? SparseMatrix(stiffness - transpose).norm() / norm : 0.0;
  result.omega2_scale = std::abs(stiffness.diagonal().sum()) / mass.diagonal().sum();
  const Modes modes = lowest_modes(SparseMatrix(0.5 * (stiffness + transpose)), mass, count);
  result.undamped_omega2 = modes.eigenvalues;
  result.shapes = modes.shapes;
  return result;
}

}  // namespace

Eigen::VectorXd LinearisedModes::undamped_hz() const {
  return undamped_omega2.array().max(0.0).sqrt() / (2.0 * M_PI);
}

int zero_rigid_modes(LinearisedModes& modes, int num_rigid) {
  int zeroed = 0;
  for (Eigen::Index i = 0; i < std::min<Eigen::Index>(num_rigid, modes.undamped_omega2.size()); ++i)
    if (std::abs(modes.undamped_omega2[i]) <= 1e-9 * modes.omega2_scale) {
      modes.undamped_omega2[i] = 0.0;
      // a rigid motion does not oscillate: its damped eigenvalues are round-off too
      if (static_cast<std::size_t>(i) < modes.damped.size()) modes.damped[static_cast<std::size_t>(i)] = {0.0, 0.0, not_a_number};
      ++zeroed;
    }
  return zeroed;
}

QuadraticEigen quadratic_eigen(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                               const Eigen::MatrixXd& stiffness) {
  MYOFEM_PROFILE_SCOPE("modes.damped_eigen");
  const Eigen::Index n = mass.rows();
  const Eigen::LLT<Eigen::MatrixXd> mass_factor(mass);
  if (mass_factor.info() != Eigen::Success) throw SolverError("modes: the mass matrix is not positive definite");
  const Eigen::MatrixXd mass_inv_stiffness = mass_factor.solve(stiffness);
  const Eigen::MatrixXd mass_inv_damping = mass_factor.solve(damping);
  // first-order form on [u; v / s]: s of the order of the frequencies keeps
  // both blocks of the companion matrix of one size (the eigenvalues are s-free)
  const double s = std::sqrt(std::max(std::abs(mass_inv_stiffness.trace()) / static_cast<double>(n), 1e-30));
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  companion.topRightCorner(n, n).diagonal().setConstant(s);
  companion.bottomLeftCorner(n, n) = -mass_inv_stiffness / s;
  companion.bottomRightCorner(n, n) = -mass_inv_damping;
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, true);
  if (solver.info() != Eigen::Success) throw SolverError("modes: the damped eigenproblem did not converge");

  // one of each conjugate pair (Eigen's real Schur form gives real roots an
  // imaginary part of exactly 0 and pairs exactly conjugate parts); a pair
  // with a roundoff-sized imaginary part is a double real root split by
  // roundoff (the slow roots of overdamped modes of one frequency): both
  // members count as real, with the real and imaginary parts of their vector
  const Eigen::VectorXcd all = solver.eigenvalues();
  const Eigen::MatrixXcd vectors = solver.eigenvectors();
  std::vector<std::pair<std::complex<double>, Eigen::VectorXcd>> kept;
  for (Eigen::Index j = 0; j < all.size(); ++j) {
    const Eigen::VectorXcd psi = vectors.col(j).head(n);
    if (all[j].imag() != 0.0 && std::abs(all[j].imag()) <= 1e-8 * std::abs(all[j]))
      kept.emplace_back(all[j].real(), all[j].imag() > 0.0 ? Eigen::VectorXd(psi.real()).cast<std::complex<double>>()
                                                          : Eigen::VectorXd(psi.imag()).cast<std::complex<double>>());
    else if (all[j].imag() >= 0.0)
      kept.emplace_back(all[j], psi);
  }
  std::sort(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return std::abs(a.first) < std::abs(b.first); });
  QuadraticEigen result;
  result.eigenvalues.resize(static_cast<Eigen::Index>(kept.size()));
  result.shapes.resize(n, static_cast<Eigen::Index>(kept.size()));
  const bool symmetric = is_symmetric(stiffness) && is_symmetric(damping) && is_symmetric(mass);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const Eigen::Index j = static_cast<Eigen::Index>(k);
    result.shapes.col(j) = kept[k].second;
    result.eigenvalues[j] =
        symmetric ? refined_eigenvalue(mass, damping, stiffness, kept[k].second, kept[k].first) : kept[k].first;
  }
  return result;
}

std::vector<DampedMode> pair_damped_modes(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& damping,
                                          const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& modes,
                                          const QuadraticEigen& damped, int count) {
  const Eigen::Index n = modes.cols();
  const Eigen::Index m = damped.eigenvalues.size();
  // each mode's roots on its own: lambda^2 + d_i lambda + k_i = 0 with the
  // modal damping and stiffness (exact for proportional damping)
  const Eigen::VectorXd modal_damping = (modes.transpose() * damping * modes).diagonal();
  const Eigen::VectorXd modal_stiffness = (modes.transpose() * stiffness * modes).diagonal();
  std::vector<std::array<std::complex<double>, 2>> predicted(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> root = std::sqrt(std::complex<double>(
        modal_damping[i] * modal_damping[i] - 4.0 * modal_stiffness[i]));
    predicted[static_cast<std::size_t>(i)] = {(-modal_damping[i] + root) / 2.0, (-modal_damping[i] - root) / 2.0};
  }
  // which modes an eigenvector involves at all (a loose filter: eigenvectors
  // of nearly equal eigenvalues mix, their values do not)
  const Eigen::MatrixXcd projection = modes.transpose().cast<std::complex<double>>() *
                                      (mass.cast<std::complex<double>>() * damped.shapes);
  const Eigen::MatrixXd weight = projection.cwiseAbs2();
  const Eigen::RowVectorXd total = weight.colwise().sum();
  // (distance to the mode's root k, mode i, eigenvalue j, root k)
  std::vector<std::tuple<double, Eigen::Index, Eigen::Index, int>> candidates;
  for (Eigen::Index j = 0; j < m; ++j) {
    const std::complex<double> lambda = damped.eigenvalues[j];
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!(weight(i, j) > 1e-6 * total[j])) continue;
      for (int k = 0; k < 2; ++k) {
        const std::complex<double> r = predicted[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
        const std::complex<double> upper(r.real(), std::abs(r.imag()));
        candidates.emplace_back(std::abs(lambda - upper) / std::max({std::abs(upper), std::abs(lambda), 1e-300}), i, j, k);
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });

  // greedy, nearest first: a mode's two roots are one complex eigenvalue
  // (both slots) or two real ones (one slot each: modes of equal frequency
  // then share the slow and the fast root one each)
  std::vector<std::vector<std::complex<double>>> roots(static_cast<std::size_t>(n));
  std::vector<std::array<bool, 2>> filled(static_cast<std::size_t>(n), {false, false});
  std::vector<bool> taken(static_cast<std::size_t>(m), false);
  for (const auto& [distance, i, j, k] : candidates) {
    if (taken[static_cast<std::size_t>(j)]) continue;
    auto& slots = filled[static_cast<std::size_t>(i)];
    const std::complex<double> lambda = damped.eigenvalues[j];
    if (lambda.imag() != 0.0) {
      if (slots[0] || slots[1]) continue;
      slots = {true, true};
    } else {
      if (slots[static_cast<std::size_t>(k)]) continue;
      slots[static_cast<std::size_t>(k)] = true;
    }
    roots[static_cast<std::size_t>(i)].push_back(lambda);
    taken[static_cast<std::size_t>(j)] = true;
  }
  std::vector<DampedMode> result;
  for (int i = 0; i < count; ++i) result.push_back(damped_mode(roots[static_cast<std::size_t>(i)]));
  return result;
}

LinearisedModes linearised_modes(const SecondOrderSystem& system, double time, const Eigen::VectorXd& displacement,
                                 const Eigen::VectorXd& velocity, int count, bool damped) {
  const int n = system.size();
  if (count < 1 || count > n) throw SolverError("modes: count must be between 1 and " + std::to_string(n));
  SparseMatrix stiffness_sparse = system.mass(), damping_sparse = system.mass();
  system.tangents(time, displacement, velocity, stiffness_sparse, damping_sparse);
  if (n > max_dense_modal_dofs) {
    if (damped)
      throw SolverError("modes: the damped problem is solved densely, for at most " +
                        std::to_string(max_dense_modal_dofs) + " free DOFs; this model has " + std::to_string(n));
    return sparse_undamped_modes(stiffness_sparse, system.mass(), count);
  }
  const Eigen::MatrixXd mass = Eigen::MatrixXd(system.mass());
  const Eigen::MatrixXd stiffness = Eigen::MatrixXd(stiffness_sparse);

  LinearisedModes result;
  const double norm = stiffness.norm();
  result.stiffness_asymmetry = norm > 0.0 ? (stiffness - stiffness.transpose()).norm() / norm : 0.0;
  result.omega2_scale = std::abs(stiffness.trace()) / mass.trace();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> undamped;
  {
    MYOFEM_PROFILE_SCOPE("modes.undamped_eigen");
    undamped.compute(0.5 * (stiffness + stiffness.transpose()), mass);
  }
  if (undamped.info() != Eigen::Success) throw SolverError("modes: the mass matrix is not positive definite");
  result.undamped_omega2 = undamped.eigenvalues().head(count);
  result.shapes = undamped.eigenvectors().leftCols(count);
  if (!damped) return result;

  const Eigen::MatrixXd damping = Eigen::MatrixXd(damping_sparse);
  const QuadraticEigen quadratic = quadratic_eigen(mass, damping, stiffness);
  result.eigenvalues = quadratic.eigenvalues;
  result.damped = pair_damped_modes(mass, damping, stiffness, undamped.eigenvectors(), quadratic, count);
  return result;
}

}  // namespace myofem::solve
