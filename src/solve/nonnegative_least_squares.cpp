#include "solve/nonnegative_least_squares.hpp"

#include "util/profiler.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace myofem::solve {

namespace {

/// The Cholesky factor L of the passive columns' Gram matrix A_P^T A_P, in
/// the order the columns joined. The Gram matrix is kept too: when columns
/// leave, the rest's is a selection of it (no products with A again).
class GrowingCholesky {
 public:
  /// @param[in] a A; @param[in] atb A^T b (both kept by reference)
  GrowingCholesky(const Eigen::MatrixXd& a, const Eigen::VectorXd& atb) : m_a(a), m_atb(atb) {}

  const std::vector<int>& columns() const { return m_columns; }

  /// Appends column j; false (nothing changed) when it is in the span of the others.
  bool append(int j) {
    MYOFEM_PROFILE_SCOPE("solve.nnls.append");
    const Eigen::Index p = static_cast<Eigen::Index>(m_columns.size());
    Eigen::VectorXd g(p);
    for (Eigen::Index k = 0; k < p; ++k) g[k] = m_a.col(m_columns[static_cast<std::size_t>(k)]).dot(m_a.col(j));
    const double diagonal = m_a.col(j).squaredNorm();
    Eigen::VectorXd l = g;
    if (p > 0) m_factor.topLeftCorner(p, p).triangularView<Eigen::Lower>().solveInPlace(l);
    const double pivot = diagonal - l.squaredNorm();
    if (!(pivot > 1e-20 * diagonal) || !(diagonal > 0.0)) return false;
    grow(p + 1);
    m_gram.block(p, 0, 1, p) = g.transpose();
    m_gram.block(0, p, p, 1) = g;
    m_gram(p, p) = diagonal;
    m_factor.block(p, 0, 1, p) = l.transpose();
    m_factor(p, p) = std::sqrt(pivot);
    m_columns.push_back(j);
    return true;
  }

  /// Keeps the columns `keep` says to (in their order) and refactors.
  void keep_only(const std::vector<char>& keep) {
    MYOFEM_PROFILE_SCOPE("solve.nnls.keep_only");
    std::vector<Eigen::Index> kept;
    for (std::size_t k = 0; k < m_columns.size(); ++k)
      if (keep[k]) kept.push_back(static_cast<Eigen::Index>(k));
    const Eigen::Index p = static_cast<Eigen::Index>(kept.size());
    Eigen::MatrixXd gram(p, p);
    for (Eigen::Index i = 0; i < p; ++i)
      for (Eigen::Index k = 0; k < p; ++k) gram(i, k) = m_gram(kept[static_cast<std::size_t>(i)], kept[static_cast<std::size_t>(k)]);
    std::vector<int> columns;
    for (Eigen::Index k : kept) columns.push_back(m_columns[static_cast<std::size_t>(k)]);
    m_columns = std::move(columns);
    m_gram.topLeftCorner(p, p) = gram;
    // each was independent of those before it when it joined, and stays so
    const Eigen::LLT<Eigen::MatrixXd> factor(gram);
    m_factor.topLeftCorner(p, p) = factor.matrixL();
  }

  /// The least-squares solution on the passive columns, in their order.
  Eigen::VectorXd solve() const {
    const Eigen::Index p = static_cast<Eigen::Index>(m_columns.size());
    Eigen::VectorXd z(p);
    for (Eigen::Index k = 0; k < p; ++k) z[k] = m_atb[m_columns[static_cast<std::size_t>(k)]];
    const auto l = m_factor.topLeftCorner(p, p).triangularView<Eigen::Lower>();
    l.solveInPlace(z);
    l.transpose().solveInPlace(z);
    return z;
  }

 private:
  void grow(Eigen::Index p) {
    if (m_factor.rows() >= p) return;
    const Eigen::Index capacity = std::max<Eigen::Index>(2 * p, 16);
    const Eigen::Index old = static_cast<Eigen::Index>(m_columns.size());
    Eigen::MatrixXd factor = Eigen::MatrixXd::Zero(capacity, capacity), gram = Eigen::MatrixXd::Zero(capacity, capacity);
    factor.topLeftCorner(old, old) = m_factor.topLeftCorner(old, old);
    gram.topLeftCorner(old, old) = m_gram.topLeftCorner(old, old);
    m_factor.swap(factor);
    m_gram.swap(gram);
  }

  const Eigen::MatrixXd& m_a;
  const Eigen::VectorXd& m_atb;
  std::vector<int> m_columns;
  Eigen::MatrixXd m_factor;  // its leading p x p block, lower triangular
  Eigen::MatrixXd m_gram;    // its leading p x p block, A_P^T A_P
};

/// Which column joins next. A full gradient A^T r streams all of A, and the
/// fit's A is too large for the cache, so a pass is what a step costs. The
/// columns whose gradient was largest at the last pass (the screen) are
/// likely to hold the next largest too: each step recomputes only theirs,
/// exactly, and takes the largest while it is still at least the largest
/// gradient left outside the screen at that pass (the columns outside were
/// all below that, and a step that lowers the residual mostly lowers them).
/// Otherwise, or when no screened column is eligible, a full pass. So the
/// final step is always a full pass: the KKT conditions are checked on every
/// column, and the early stop is decided by the true residual.
class GradientScreen {
 public:
  /// @param[in] size 0: a full pass every step (Lawson and Hanson's own)
  GradientScreen(Eigen::Index n, double gradient_floor, int size, int& passes)
      : m_n(n), m_floor(gradient_floor), m_size(size), m_passes(passes) {}

  /// The eligible column with the largest positive gradient, -1 when none.
  int next(const Eigen::MatrixXd& a, const Eigen::VectorXd& residual, const std::vector<char>& in_passive,
           const std::vector<char>& refused) {
    auto eligible = [&](int j) { return !in_passive[static_cast<std::size_t>(j)] && !refused[static_cast<std::size_t>(j)]; };
    int best = -1;
    double largest = m_floor;
    MYOFEM_PROFILE_SCOPE("solve.nnls.screen");
    for (int j : m_screen)
      if (eligible(j)) {
        const double g = a.col(j).dot(residual);
        if (g > largest) {
          largest = g;
          best = j;
        }
      }
    if (best >= 0 && largest >= m_threshold) return best;
    Eigen::VectorXd gradient;
    {
      MYOFEM_PROFILE_SCOPE("solve.nnls.gradient");
      gradient.noalias() = a.transpose() * residual;
    }
    ++m_passes;
    m_screen.clear();
    for (Eigen::Index j = 0; j < m_n; ++j)
      if (eligible(static_cast<int>(j)) && gradient[j] > m_floor) m_screen.push_back(static_cast<int>(j));
    if (m_screen.empty()) return -1;
    auto larger = [&](int i, int j) { return gradient[i] > gradient[j] || (gradient[i] == gradient[j] && i < j); };
    best = *std::min_element(m_screen.begin(), m_screen.end(), larger);
    if (static_cast<Eigen::Index>(m_screen.size()) > m_size) {
      std::nth_element(m_screen.begin(), m_screen.begin() + m_size, m_screen.end(), larger);
      m_threshold = gradient[m_screen[static_cast<std::size_t>(m_size)]];  // the largest left outside
      m_screen.resize(static_cast<std::size_t>(m_size));
    } else {
      m_threshold = m_floor;  // every positive gradient is screened
    }
    return best;
  }

 private:
  Eigen::Index m_n;
  double m_floor;
  Eigen::Index m_size;
  int& m_passes;
  std::vector<int> m_screen;
  double m_threshold = 0.0;
};

/// Enough columns that a pass serves several steps, few enough that a step
/// over them costs a small part of a pass.
int default_screen(Eigen::Index n) {
  return static_cast<int>(std::max<Eigen::Index>(8, n / 16));
}

}  // namespace

NonnegativeLeastSquares nonnegative_least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                                                  double relative_tolerance, int max_iterations,
                                                  int screened_columns) {
  if (a.rows() != b.size())
    throw std::invalid_argument("nonnegative_least_squares: A has " + std::to_string(a.rows()) + " rows, b " +
                                std::to_string(b.size()));
  const Eigen::Index n = a.cols();
  if (max_iterations < 0) max_iterations = static_cast<int>(3 * n);
  NonnegativeLeastSquares out;
  out.x = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd residual = b;
  const double target = relative_tolerance * b.norm();
  // a gradient below this is zero: round-off of A^T r for r at the solution
  const Eigen::VectorXd atb = a.transpose() * b;
  const double gradient_floor = 1e-11 * std::max(1.0, atb.cwiseAbs().maxCoeff());

  GrowingCholesky passive(a, atb);
  GradientScreen screen(n, gradient_floor, screened_columns < 0 ? default_screen(n) : screened_columns, out.gradient_passes);
  std::vector<char> in_passive(static_cast<std::size_t>(n), 0), refused(static_cast<std::size_t>(n), 0);
  while (true) {
    out.residual_norm = residual.norm();
    if (relative_tolerance > 0.0 && out.residual_norm <= target) {
      out.converged = true;
      break;
    }
    if (out.iterations >= max_iterations) break;
    // the column whose gradient is largest joins (one in the passive span is refused until x changes)
    const int best = screen.next(a, residual, in_passive, refused);
    if (best < 0) {
      out.converged = relative_tolerance <= 0.0 || out.residual_norm <= target;
      break;
    }
    if (!passive.append(best)) {
      refused[static_cast<std::size_t>(best)] = 1;
      continue;
    }
    in_passive[static_cast<std::size_t>(best)] = 1;
    ++out.iterations;
    std::fill(refused.begin(), refused.end(), 0);

    // the inner loop: step toward the passive set's solution until it is feasible
    while (true) {
      const Eigen::VectorXd z = passive.solve();
      const std::vector<int>& columns = passive.columns();
      double alpha = 1.0;
      std::size_t blocking = columns.size();  // the column that reaches zero first
      for (std::size_t k = 0; k < columns.size(); ++k)
        if (z[static_cast<Eigen::Index>(k)] <= 0.0) {
          const double xk = out.x[columns[k]];
          const double step = xk / (xk - z[static_cast<Eigen::Index>(k)]);
          if (step < alpha) {
            alpha = step;
            blocking = k;
          }
        }
      if (alpha >= 1.0) {
        for (std::size_t k = 0; k < columns.size(); ++k) out.x[columns[k]] = z[static_cast<Eigen::Index>(k)];
        break;
      }
      std::vector<char> keep(columns.size(), 1);
      for (std::size_t k = 0; k < columns.size(); ++k) {
        double& xk = out.x[columns[k]];
        xk += alpha * (z[static_cast<Eigen::Index>(k)] - xk);
        if (k == blocking || xk <= 1e-14 * std::abs(z[static_cast<Eigen::Index>(k)])) {
          xk = 0.0;
          keep[k] = 0;
          in_passive[static_cast<std::size_t>(columns[k])] = 0;
        }
      }
      passive.keep_only(keep);
    }
    // b - A_P x_P: the passive columns only (a product with all of A would double each step's cost)
    MYOFEM_PROFILE_SCOPE("solve.nnls.residual");
    residual = b;
    for (int j : passive.columns()) residual.noalias() -= out.x[j] * a.col(j);
  }
  return out;
}

}  // namespace myofem::solve
