#include "solve/reduced_cubature.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "solve/nonnegative_least_squares.hpp"
#include "util/errors.hpp"
#include "util/profiler.hpp"

namespace myofem::solve {

namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// The candidates' projected forces Phi_e^T g_e at every sample: A, a
/// block of r rows per sample (a column per candidate, so one column is an
/// r x samples matrix). Element by element, so each reads its rows of Phi
/// once for all the samples (sample by sample read all of Phi per sample).
/// unphysical[s] = 1 where an element inverted at sample s (its rows are then meaningless).
/// exact = A 1, summed as the columns are made (A is too large to read again cheaply).
Eigen::MatrixXd projected_forces(const ElementRemainder& remainder, const Eigen::MatrixXd& basis,
                                 const std::vector<CubatureSample>& samples, const std::vector<int>& candidates,
                                 std::vector<char>& unphysical, Eigen::VectorXd& exact) {
  const Eigen::Index r = basis.cols(), count = static_cast<Eigen::Index>(samples.size());
  Eigen::MatrixXd coordinates(r, count), rates(r, count);
  for (Eigen::Index s = 0; s < count; ++s) {
    coordinates.col(s) = samples[static_cast<std::size_t>(s)].coordinates;
    rates.col(s) = samples[static_cast<std::size_t>(s)].rates;
  }
  // every sample's u and v in one product each (reads Phi once), a DOF's values over the samples side by side
  const RowMajorMatrix u = basis * coordinates, v = basis * rates;
  unphysical.assign(samples.size(), 0);
  Eigen::MatrixXd a(r * count, static_cast<Eigen::Index>(candidates.size()));
  exact.setZero(r * count);
  Eigen::MatrixXd phi_e, u_e, v_e, forces;
  Eigen::VectorXd ue, ve, fe;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const std::vector<int>& dofs = remainder.element_dofs(candidates[c]);
    const Eigen::Index d = static_cast<Eigen::Index>(dofs.size());
    phi_e.setZero(d, r);
    u_e.setZero(d, count);
    v_e.setZero(d, count);
    for (Eigen::Index i = 0; i < d; ++i)
      if (const int dof = dofs[static_cast<std::size_t>(i)]; dof >= 0) {
        phi_e.row(i) = basis.row(dof);
        u_e.row(i) = u.row(dof);
        v_e.row(i) = v.row(dof);
      }
    forces.setZero(d, count);
    for (Eigen::Index s = 0; s < count; ++s) {
      const CubatureSample& sample = samples[static_cast<std::size_t>(s)];
      if (unphysical[static_cast<std::size_t>(s)]) continue;
      ue = u_e.col(s);
      ve = v_e.col(s);
      try {
        sample.remainder->element_force(candidates[c], sample.time, ue, ve, fe);
      } catch (const SolverError&) {
        unphysical[static_cast<std::size_t>(s)] = 1;  // a state the motion cannot reach (an inverted element)
        continue;
      }
      forces.col(s) = fe;
    }
    Eigen::Map<Eigen::MatrixXd>(a.col(static_cast<Eigen::Index>(c)).data(), r, count).noalias() =
        phi_e.transpose() * forces;
    exact += a.col(static_cast<Eigen::Index>(c));
  }
  return a;
}

}  // namespace

CubatureRule every_element(const ElementRemainder& remainder) {
  CubatureRule rule;
  for (int e = 0; e < remainder.num_elements(); ++e) {
    rule.elements.push_back(e);
    rule.weights.push_back(1.0);
  }
  return rule;
}

CubatureFit fit_cubature(const ElementRemainder& remainder, const Eigen::MatrixXd& basis,
                         const std::vector<CubatureSample>& samples, double tolerance) {
  MYOFEM_PROFILE_SCOPE("reduction.cubature");
  const Eigen::Index r = basis.cols();
  CubatureFit fit;
  std::vector<int> candidates;
  for (int e = 0; e < remainder.num_elements(); ++e) {
    if (remainder.exact(e)) {
      fit.rule.elements.push_back(e);
      fit.rule.weights.push_back(1.0);
      ++fit.num_exact;
    } else {
      candidates.push_back(e);
    }
  }
  fit.num_candidates = static_cast<int>(candidates.size());
  if (candidates.empty()) return fit;

  for (const CubatureSample& sample : samples) {
    if (!sample.remainder || sample.remainder->num_elements() != remainder.num_elements())
      throw std::invalid_argument("fit_cubature: a sample without the remainder's elements");
    if (sample.coordinates.size() != r || sample.rates.size() != r)
      throw std::invalid_argument("fit_cubature: a sample of " + std::to_string(sample.coordinates.size()) +
                                  " coordinates for a basis of " + std::to_string(r));
  }
  std::vector<char> unphysical;
  Eigen::MatrixXd a;
  Eigen::VectorXd exact;
  {
    MYOFEM_PROFILE_SCOPE("reduction.cubature.samples");
    a = projected_forces(remainder, basis, samples, candidates, unphysical, exact);
  }
  // each sample's block scaled by 1 / ||its exact projection|| so each counts alike; left out (their rows
  // zeroed, which neither the residual nor the gradient sees, rather than A copied without them): the
  // unphysical samples, and those without force to fit (a relaxed fiber-free state, e.g. rest)
  Eigen::VectorXd scale = Eigen::VectorXd::Zero(a.rows());
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const Eigen::Index at = r * static_cast<Eigen::Index>(s);
    const double norm = exact.segment(at, r).norm();
    if (unphysical[s]) {
      ++fit.num_unphysical;
      a.middleRows(at, r).setZero();
    } else if (!(norm > 0.0)) {
      a.middleRows(at, r).setZero();
    } else {
      scale.segment(at, r).setConstant(1.0 / norm);
      ++fit.num_samples;
    }
  }
  if (fit.num_samples == 0) return fit;  // the candidates never load the basis: none is needed
  a.array().colwise() *= scale.array();  // one pass
  const Eigen::VectorXd b = exact.cwiseProduct(scale);
  MYOFEM_PROFILE_SCOPE("reduction.cubature.nnls");
  const NonnegativeLeastSquares weights = nonnegative_least_squares(a, b, tolerance);
  fit.relative_error = weights.residual_norm / b.norm();
  for (std::size_t c = 0; c < candidates.size(); ++c)
    if (weights.x[static_cast<Eigen::Index>(c)] > 0.0) {
      fit.rule.elements.push_back(candidates[c]);
      fit.rule.weights.push_back(weights.x[static_cast<Eigen::Index>(c)]);
      ++fit.num_kept;
    }
  return fit;
}

ReducedCubature::ReducedCubature(const ElementRemainder& remainder, const Eigen::MatrixXd& basis, CubatureRule rule)
    : m_remainder(remainder), m_rule(std::move(rule)) {
  if (m_rule.elements.size() != m_rule.weights.size())
    throw std::invalid_argument("ReducedCubature: one weight per element is needed");
  std::unordered_map<int, int> row_of;  // free DOF -> its row in m_basis_rows
  std::vector<int> dofs_kept;
  for (int e : m_rule.elements) {
    if (e < 0 || e >= remainder.num_elements())
      throw std::invalid_argument("ReducedCubature: no element " + std::to_string(e));
    std::vector<int> local;
    for (int dof : remainder.element_dofs(e)) {
      if (dof < 0) {
        local.push_back(-1);  // the zero row, numbered below
        continue;
      }
      auto [it, inserted] = row_of.emplace(dof, static_cast<int>(dofs_kept.size()));
      if (inserted) dofs_kept.push_back(dof);
      local.push_back(it->second);
    }
    m_local.push_back(std::move(local));
  }
  const int zero_row = static_cast<int>(dofs_kept.size());
  for (auto& local : m_local)
    for (int& row : local)
      if (row < 0) row = zero_row;
  m_basis_rows.setZero(zero_row + 1, basis.cols());
  for (int i = 0; i < zero_row; ++i) m_basis_rows.row(i) = basis.row(dofs_kept[static_cast<std::size_t>(i)]);
}

void ReducedCubature::gather(std::size_t k) const {
  const std::vector<int>& local = m_local[k];
  m_ue.resize(static_cast<Eigen::Index>(local.size()));
  m_ve.resize(static_cast<Eigen::Index>(local.size()));
  for (std::size_t i = 0; i < local.size(); ++i) {
    m_ue[static_cast<Eigen::Index>(i)] = m_u[local[i]];
    m_ve[static_cast<Eigen::Index>(i)] = m_v[local[i]];
  }
}

void ReducedCubature::add_force(double time, const Eigen::VectorXd& coordinates, const Eigen::VectorXd& rates,
                                Eigen::VectorXd& force) const {
  MYOFEM_PROFILE_SCOPE("solve.reduced.cubature_force");
  m_u.noalias() = m_basis_rows * coordinates;
  m_v.noalias() = m_basis_rows * rates;
  m_f.setZero(m_basis_rows.rows());
  for (std::size_t k = 0; k < m_local.size(); ++k) {
    gather(k);
    m_remainder.element_force(m_rule.elements[k], time, m_ue, m_ve, m_fe);
    const double w = m_rule.weights[k];
    const std::vector<int>& local = m_local[k];
    for (std::size_t i = 0; i < local.size(); ++i) m_f[local[i]] += w * m_fe[static_cast<Eigen::Index>(i)];
  }
  force.noalias() += m_basis_rows.transpose() * m_f;
}

void ReducedCubature::tangents(double time, const Eigen::VectorXd& coordinates, const Eigen::VectorXd& rates,
                               Eigen::MatrixXd& stiffness, Eigen::MatrixXd& damping) const {
  MYOFEM_PROFILE_SCOPE("solve.reduced.cubature_tangents");
  const Eigen::Index r = m_basis_rows.cols();
  m_u.noalias() = m_basis_rows * coordinates;
  m_v.noalias() = m_basis_rows * rates;
  // K_S Phi_S and D_S Phi_S element by element: each element's K_e meets its own rows of Phi
  m_k_rows.setZero(m_basis_rows.rows(), r);
  m_d_rows.setZero(m_basis_rows.rows(), r);
  for (std::size_t k = 0; k < m_local.size(); ++k) {
    gather(k);
    m_remainder.element_tangents(m_rule.elements[k], time, m_ue, m_ve, m_ke, m_de);
    const std::vector<int>& local = m_local[k];
    const Eigen::Index m = static_cast<Eigen::Index>(local.size());
    m_element_rows.resize(m, r);
    for (Eigen::Index i = 0; i < m; ++i) m_element_rows.row(i) = m_basis_rows.row(local[static_cast<std::size_t>(i)]);
    const double w = m_rule.weights[k];
    for (Eigen::Index i = 0; i < m; ++i) {
      const int row = local[static_cast<std::size_t>(i)];
      for (Eigen::Index j = 0; j < m; ++j) {
        const double kij = w * m_ke(i, j), dij = w * m_de(i, j);
        if (kij != 0.0) m_k_rows.row(row).noalias() += kij * m_element_rows.row(j);
        if (dij != 0.0) m_d_rows.row(row).noalias() += dij * m_element_rows.row(j);
      }
    }
  }
  stiffness.noalias() = m_basis_rows.transpose() * m_k_rows;
  damping.noalias() = m_basis_rows.transpose() * m_d_rows;
}

}  // namespace myofem::solve
