#include "solve/sparse_cholesky.hpp"

#include <Eigen/CholmodSupport>

#include "util/errors.hpp"

namespace myofem::solve {

struct SparseCholesky::Impl {
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> llt;
  Eigen::Index rows = -1;
  Eigen::Index nonzeros = -1;
};

SparseCholesky::SparseCholesky() : m_impl(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::factorize(const SparseMatrix& a) {
  if (a.rows() != m_impl->rows || a.nonZeros() != m_impl->nonzeros) {
    m_impl->llt.analyzePattern(a);
    m_impl->rows = a.rows();
    m_impl->nonzeros = a.nonZeros();
  }
  m_impl->llt.factorize(a);
  ++m_num_factorizations;
  if (m_impl->llt.info() != Eigen::Success)
    throw SolverError("sparse Cholesky factorisation failed: the matrix is not positive definite"
                      " (is the body held by a [[fixed]] node set?)");
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const { return m_impl->llt.solve(b); }

}  // namespace myofem::solve
