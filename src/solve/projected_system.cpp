#include "solve/projected_system.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "util/profiler.hpp"

namespace myofem::solve {

namespace {

/// Phi^T A Phi for a sparse A (any pattern), r x r.
Eigen::MatrixXd project(const SparseMatrix& matrix, const Eigen::MatrixXd& basis) {
  if (matrix.nonZeros() == 0) return Eigen::MatrixXd::Zero(basis.cols(), basis.cols());
  const Eigen::MatrixXd product = matrix * basis;
  return basis.transpose() * product;
}

}  // namespace

void ProjectedSystem::TangentProjection::project(const SparseMatrix& matrix, const Eigen::MatrixXd& basis,
                                                 Eigen::MatrixXd& out) {
  const Eigen::Index n = basis.rows(), r = basis.cols();
  if (matrix.nonZeros() == 0) {
    out.setZero(r, r);
    return;
  }
  // the rows A has entries in (a pattern kept between calls: checked by its size)
  if (matrix.nonZeros() != m_pattern_size || m_basis_by_rows.rows() != n || m_basis_by_rows.cols() != r) {
    std::vector<char> used(static_cast<std::size_t>(n), 0);
    for (Eigen::Index k = 0; k < matrix.outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(matrix, k); it; ++it) used[static_cast<std::size_t>(it.row())] = 1;
    m_rows.clear();
    m_row_slot.assign(static_cast<std::size_t>(n), -1);
    for (Eigen::Index i = 0; i < n; ++i)
      if (used[static_cast<std::size_t>(i)]) {
        m_row_slot[static_cast<std::size_t>(i)] = static_cast<int>(m_rows.size());
        m_rows.push_back(static_cast<int>(i));
      }
    m_pattern_size = matrix.nonZeros();
    m_basis_rows.resize(static_cast<Eigen::Index>(m_rows.size()), r);
    for (std::size_t i = 0; i < m_rows.size(); ++i)
      m_basis_rows.row(static_cast<Eigen::Index>(i)) = basis.row(m_rows[i]);
    m_basis_by_rows = basis;  // row-major: each nonzero meets one contiguous row of Phi
  }
  // (A Phi) over the rows A touches: each nonzero a_ik adds a_ik Phi(k, :) to
  // row i, so A is read once and Phi's rows stream contiguously (the
  // column-by-column sparse product reads A r times)
  m_product_rows.setZero(static_cast<Eigen::Index>(m_rows.size()), r);
  const double* values = matrix.valuePtr();
  const int* inner = matrix.innerIndexPtr();
  const int* outer = matrix.outerIndexPtr();
  const int* counts = matrix.isCompressed() ? nullptr : matrix.innerNonZeroPtr();
  for (Eigen::Index k = 0; k < matrix.outerSize(); ++k) {
    const auto source = m_basis_by_rows.row(k);
    const Eigen::Index end = outer[k] + (counts ? counts[k] : outer[k + 1] - outer[k]);
    for (Eigen::Index p = outer[k]; p < end; ++p)
      m_product_rows.row(m_row_slot[static_cast<std::size_t>(inner[p])]).noalias() += values[p] * source;
  }
  out.noalias() = m_basis_rows.transpose() * m_product_rows;
}

namespace {

/// Writes a dense r x r matrix into a sparse one that stores every entry
/// (column-major values, as Eigen keeps them).
void write_dense(const Eigen::MatrixXd& dense, SparseMatrix& target) {
  if (target.rows() != dense.rows() || target.nonZeros() != dense.size() || !target.isCompressed())
    throw std::logic_error("ProjectedSystem: the tangent matrices must have mass()'s (full) pattern");
  std::copy_n(dense.data(), dense.size(), target.valuePtr());
}

}  // namespace

ProjectedSystem::ProjectedSystem(const SecondOrderSystem& full, Eigen::MatrixXd basis, const LinearForceSplit* split,
                                 SplitProjections* projections, const Eigen::MatrixXd* mass_basis,
                                 const ProjectedLinearPart* linear)
    : m_full(full), m_basis(std::move(basis)), m_split(split) {
  const int n = full.size();
  const Eigen::Index r = m_basis.cols();
  if (m_basis.rows() != n)
    throw std::invalid_argument("ProjectedSystem: the basis has " + std::to_string(m_basis.rows()) +
                                " rows, the system " + std::to_string(n) + " DOFs");
  if (r < 1) throw std::invalid_argument("ProjectedSystem: the basis has no vectors");
  const bool have_mass_basis = mass_basis && mass_basis->rows() == n && mass_basis->cols() == r;
  const Eigen::MatrixXd gram = have_mass_basis ? Eigen::MatrixXd(m_basis.transpose() * *mass_basis)
                                               : Eigen::MatrixXd(m_basis.transpose() * (full.mass() * m_basis));
  const double deviation = (gram - Eigen::MatrixXd::Identity(r, r)).cwiseAbs().maxCoeff();
  if (!(deviation <= 1e-8))
    throw std::invalid_argument("ProjectedSystem: the basis is not M-orthonormal (|Phi^T M Phi - I| = " +
                                std::to_string(deviation) + ")");

  // the identity with every entry stored, so that any tangent fits its pattern
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(r * r));
  for (Eigen::Index j = 0; j < r; ++j)
    for (Eigen::Index i = 0; i < r; ++i)
      entries.emplace_back(static_cast<int>(i), static_cast<int>(j), i == j ? 1.0 : 0.0);
  m_mass.resize(r, r);
  m_mass.setFromTriplets(entries.begin(), entries.end());
  m_mass.makeCompressed();

  if (m_split) {
    if (linear) {
      if (linear->stiffness.rows() != r || linear->stiffness.cols() != r || linear->damping.rows() != r ||
          linear->damping.cols() != r || linear->constant_force.size() != r)
        throw std::invalid_argument("ProjectedSystem: the given linear part is not of a basis of " + std::to_string(r) +
                                    " vectors");
      m_linear_stiffness = linear->stiffness;
      m_linear_damping = linear->damping;
    } else if (projections && projections->of(*m_split)) {
      m_linear_stiffness = projections->stiffness.project(m_basis);
      m_linear_damping = projections->damping.project(m_basis);
    } else {
      m_linear_stiffness = project(m_split->linear_stiffness(), m_basis);
      m_linear_damping = project(m_split->linear_damping(), m_basis);
    }
    m_constant_force = linear ? linear->constant_force : Eigen::VectorXd(m_basis.transpose() * m_split->constant_force());
    m_full_stiffness.resize(n, n);  // the remainder's own (small) pattern grows as it inserts
    m_full_damping.resize(n, n);
  } else {
    m_full_stiffness = full.mass();
    m_full_damping = full.mass();
  }
  m_u.resize(n);
  m_v.resize(n);
  m_f.resize(n);
}

void ProjectedSystem::force(double time, const Eigen::VectorXd& coordinates, const Eigen::VectorXd& rates,
                            Eigen::VectorXd& force) const {
  MYOFEM_PROFILE_SCOPE("solve.reduced.force");
  if (m_cubature) {
    force = m_constant_force;
    force.noalias() -= m_linear_stiffness * coordinates;
    force.noalias() -= m_linear_damping * rates;
    m_cubature->add_force(time, coordinates, rates, force);
    if (m_added_damping.size() > 0) force.noalias() -= m_added_damping * rates;
    return;
  }
  // two matrix-vector products: a product with [q q'] would pack all of Phi each call
  m_u.noalias() = m_basis * coordinates;
  m_v.noalias() = m_basis * rates;
  if (m_split) {
    m_split->remainder_force(time, m_u, m_v, m_f);
    force = m_constant_force;
    force.noalias() -= m_linear_stiffness * coordinates;
    force.noalias() -= m_linear_damping * rates;
    force.noalias() += m_basis.transpose() * m_f;
  } else {
    m_full.force(time, m_u, m_v, m_f);
    force.noalias() = m_basis.transpose() * m_f;
  }
  if (m_added_damping.size() > 0) force.noalias() -= m_added_damping * rates;
}

void ProjectedSystem::set_cubature(const ReducedCubature* cubature) {
  if (cubature && !m_split) throw std::invalid_argument("ProjectedSystem: a cubature needs the force's linear split");
  m_cubature = cubature;
}

void ProjectedSystem::set_added_damping(Eigen::MatrixXd damping) {
  if (damping.size() > 0 && (damping.rows() != size() || damping.cols() != size()))
    throw std::invalid_argument("ProjectedSystem: the added damping must be r x r");
  m_added_damping = std::move(damping);
}

Eigen::MatrixXd critical_damping_above(const ProjectedSystem& system, double time, const Eigen::VectorXd& coordinates,
                                       const Eigen::VectorXd& rates, double cutoff_omega, int* num_damped) {
  Eigen::MatrixXd stiffness, damping;
  system.dense_tangents(time, coordinates, rates, stiffness, damping);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> modes(0.5 * (stiffness + stiffness.transpose()));
  const Eigen::Index r = stiffness.rows();
  Eigen::MatrixXd added = Eigen::MatrixXd::Zero(r, r);
  int count = 0;
  for (Eigen::Index i = 0; i < r; ++i) {
    const double omega = std::sqrt(std::max(0.0, modes.eigenvalues()[i]));
    if (!(omega > cutoff_omega)) continue;
    const Eigen::VectorXd psi = modes.eigenvectors().col(i);
    const double missing = 2.0 * omega - psi.dot(damping * psi);
    if (missing > 0.0) {
      added.noalias() += missing * psi * psi.transpose();
      ++count;
    }
  }
  if (num_damped) *num_damped = count;
  return added;
}

void ProjectedSystem::dense_tangents(double time, const Eigen::VectorXd& coordinates, const Eigen::VectorXd& rates,
                                     Eigen::MatrixXd& stiffness, Eigen::MatrixXd& damping) const {
  MYOFEM_PROFILE_SCOPE("solve.reduced.tangents");
  if (m_cubature) {
    m_cubature->tangents(time, coordinates, rates, stiffness, damping);
    stiffness += m_linear_stiffness;
    damping += m_linear_damping;
    if (m_added_damping.size() > 0) damping += m_added_damping;
    return;
  }
  m_u.noalias() = m_basis * coordinates;
  m_v.noalias() = m_basis * rates;
  if (m_split) {
    m_split->remainder_tangents(time, m_u, m_v, m_full_stiffness, m_full_damping);
    m_stiffness_projection.project(m_full_stiffness, m_basis, stiffness);
    stiffness += m_linear_stiffness;
  } else {
    m_full.tangents(time, m_u, m_v, m_full_stiffness, m_full_damping);
    m_stiffness_projection.project(m_full_stiffness, m_basis, stiffness);
  }
  if (m_static_only) {
    damping.setZero(size(), size());
    return;
  }
  m_damping_projection.project(m_full_damping, m_basis, damping);
  if (m_split) damping += m_linear_damping;
  if (m_added_damping.size() > 0) damping += m_added_damping;
}

void ProjectedSystem::tangents(double time, const Eigen::VectorXd& coordinates, const Eigen::VectorXd& rates,
                               SparseMatrix& stiffness, SparseMatrix& damping) const {
  dense_tangents(time, coordinates, rates, m_dense_stiffness, m_dense_damping);
  write_dense(m_dense_stiffness, stiffness);
  write_dense(m_dense_damping, damping);
}

Eigen::VectorXd ProjectedSystem::coordinates_of(const Eigen::VectorXd& displacement) const {
  return m_basis.transpose() * (m_full.mass() * displacement);
}

}  // namespace myofem::solve
