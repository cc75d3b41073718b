#include "solve/sparse_cholesky.hpp"

#include <cholmod.h>
#include <dlfcn.h>

#include <algorithm>
#include <limits>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "solve/cholmod_huge_pages.hpp"
#include "solve/compressed_pattern.hpp"
#include "solve/singular_pivot.hpp"
#include "util/errors.hpp"

namespace myofem::solve {
namespace {

constexpr double simplicial_below_flops_per_entry = 100.0;

// From this size on the analysis tries AMD and CHOLMOD's nested dissection
// cut down to leaves of 4 nodes with no constrained minimum degree after it
// (methods 1 and 6 of the nine it can try) and keeps the one with the smaller
// nnz(L): that nested dissection filled least of all nine on every large
// matrix measured, at a quarter of the analysis time. Below this size the
// analysis tries AMD and AMD of the graph with each node's DOFs merged into
// one vertex (compressed_pattern.hpp), which fills less there; on large
// matrices the compressed graph loses the vertex weights CHOLMOD's nested
// dissection keeps when it merges the DOFs itself. The measurements: the
// README's Benchmarks, "What was made faster".
constexpr Eigen::Index candidate_orderings_from_rows = 2000;

// The supernodes of these meshes are small: OpenBLAS's threads cost more than
// they give and make the results depend on the thread count. One thread
// unless the user asks otherwise; found at run time, so any BLAS links.
// CHOLMOD's own OpenMP loops (Debian builds it with libgomp, 4 threads) are
// made single-threaded too: their spinning team costs CPU, much of it in the
// kernel. max-active-levels 0 makes every parallel region a team of one.
// OMP_NUM_THREADS=1 is honoured the same way: CHOLMOD's num_threads clause
// would otherwise override it.
//
// OpenBLAS starts its worker threads when it loads, and each spins on
// sched_yield for a while waiting for work that never comes; with one thread
// wanted they are stopped (joined) as this library loads. The measurements:
// the README's Benchmarks.
void limit_numeric_threads() {
  static const bool done = [] {
    using SetCount = void (*)(int);
    using Shutdown = int (*)();
    const char* omp_threads = std::getenv("OMP_NUM_THREADS");
    const char* blas_threads = std::getenv("OPENBLAS_NUM_THREADS");
    if ((!blas_threads && !omp_threads) || (blas_threads && std::strcmp(blas_threads, "1") == 0)) {
      if (auto* set = reinterpret_cast<SetCount>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) {
        set(1);
        if (auto* stop = reinterpret_cast<Shutdown>(dlsym(RTLD_DEFAULT, "blas_thread_shutdown_"))) stop();
      }
    }
    if (!omp_threads || std::strcmp(omp_threads, "1") == 0)
      if (auto* set = reinterpret_cast<SetCount>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"))) set(0);
    return true;
  }();
  (void)done;
}

// At load, not at the first factorisation: the workers spin from the start.
[[maybe_unused]] const bool numeric_threads_limited_at_load = (limit_numeric_threads(), true);

// a common as every analysis and factorisation here wants it
void start_common(cholmod_common& common) {
  use_huge_pages_for_large_blocks();
  cholmod_start(&common);
  // CHOLMOD would print its warnings ("not positive definite") on stdout,
  // where `modes` and `static` write their results; its status codes come
  // back to factorize(), which reports them
  common.print = 0;
  // Simplicial below 100 flops per factor entry, supernodal above (CHOLMOD
  // picks at analysis, from the pattern only, so the choice is
  // deterministic). CHOLMOD's own switch (40) keeps the small ones
  // supernodal, where BLAS calls on tiny supernodes cost more than they save
  // (the README's Benchmarks: the table by matrix size).
  common.supernodal = CHOLMOD_AUTO;
  common.supernodal_switch = simplicial_below_flops_per_entry;
}

// a non-owning CHOLMOD view of the lower triangle of a compressed matrix
cholmod_sparse lower_view(const SparseMatrix& a) {
  cholmod_sparse view;
  std::memset(&view, 0, sizeof view);
  view.nrow = static_cast<size_t>(a.rows());
  view.ncol = static_cast<size_t>(a.cols());
  view.nzmax = static_cast<size_t>(a.nonZeros());
  view.p = const_cast<int*>(a.outerIndexPtr());
  view.i = const_cast<int*>(a.innerIndexPtr());
  view.x = const_cast<double*>(a.valuePtr());
  view.stype = -1;  // symmetric, lower triangle used
  view.itype = CHOLMOD_INT;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  view.sorted = 1;
  view.packed = 1;
  return view;
}

// The analysis of a pattern, never changed once made: shared by every
// factorisation that takes it (the mass solver's and the Newton solver's),
// which copy only the symbolic factor they fill.
struct Analysis {
  cholmod_common common;  // the one its factor was allocated with
  cholmod_factor* symbolic = nullptr;
  // the pattern of the permuted matrix the numeric factorisation reads
  // (supernodal: tril(PAP'), simplicial: triu(PAP')), as cholmod_factorize's
  // transposes would build it anew at every call, and the position in a's
  // values of each of its entries
  std::vector<int> permuted_p, permuted_i, source;
  // the analysed pattern
  std::vector<int> outer, inner;

  Analysis() { start_common(common); }
  ~Analysis() {
    cholmod_free_factor(&symbolic, &common);
    cholmod_finish(&common);
  }
  Analysis(const Analysis&) = delete;
  Analysis& operator=(const Analysis&) = delete;

  void analyse(const SparseMatrix& a);
  void permute(const SparseMatrix& a);
};

// AMD's ordering of a's compressed graph, expanded (empty when no columns
// merge, or when AMD fails: AMD of a itself is tried anyway); method[0] of
// the common holds AMD's parameters
std::vector<int> compressed_amd_ordering(const SparseMatrix& a, cholmod_common& common) {
  const CompressedPattern pattern = compress_pattern(a);
  if (pattern.size() == a.rows()) return {};
  cholmod_sparse graph;
  std::memset(&graph, 0, sizeof graph);
  graph.nrow = graph.ncol = static_cast<size_t>(pattern.size());
  graph.nzmax = pattern.lower_inner.size();
  graph.p = const_cast<int*>(pattern.lower_outer.data());
  graph.i = const_cast<int*>(pattern.lower_inner.data());
  graph.stype = -1;
  graph.itype = CHOLMOD_INT;
  graph.xtype = CHOLMOD_PATTERN;
  graph.dtype = CHOLMOD_DOUBLE;
  graph.sorted = 1;
  graph.packed = 1;
  std::vector<int> order(static_cast<std::size_t>(pattern.size()));
  common.current = 0;
  if (!cholmod_amd(&graph, nullptr, 0, order.data(), &common)) {
    common.status = CHOLMOD_OK;
    return {};
  }
  return expand_ordering(pattern, order);
}

void Analysis::analyse(const SparseMatrix& a) {
  cholmod_sparse view = lower_view(a);
  const auto amd = common.method[1];
  std::vector<int> given;
  common.method[0] = amd;
  if (a.rows() >= candidate_orderings_from_rows) {
    const auto nested_dissection = common.method[6];  // leaves of 4, no CAMD
    common.nmethods = 2;
    common.method[1] = nested_dissection;
  } else {
    given = compressed_amd_ordering(a, common);
    common.nmethods = given.empty() ? 1 : 2;
    common.method[1].ordering = CHOLMOD_GIVEN;
  }
  symbolic = cholmod_analyze_p(&view, given.empty() ? nullptr : given.data(), nullptr, 0, &common);
  if (!symbolic)
    throw SolverError("sparse Cholesky analysis failed (CHOLMOD status " + std::to_string(common.status) + ")");
  permute(a);
  cholmod_free_work(&common);  // the analysis is done: its common keeps only the factor
  outer.assign(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1);
  inner.assign(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros());
}

// The pattern of the permuted matrix in the order CHOLMOD's transposes leave
// it, so that the factorisation adds up in the same order: triu(PAP') is one
// transpose (each column's rows unsorted); tril(PAP') transposes that again
// (rows sorted). Each entry keeps the position in a it came from.
void Analysis::permute(const SparseMatrix& a) {
  const int n = static_cast<int>(a.rows());
  const int* perm = static_cast<const int*>(symbolic->Perm);
  std::vector<int> inverse(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) inverse[static_cast<std::size_t>(perm[k])] = k;
  const int* a_outer = a.outerIndexPtr();
  const int* a_inner = a.innerIndexPtr();
  // visit(min, max, position) for each entry of a's lower triangle (all
  // CHOLMOD reads) with its permuted row and column, a's columns in their
  // permuted order, as CHOLMOD's transpose takes them
  auto for_each_entry = [&](auto visit) {
    for (int new_j = 0; new_j < n; ++new_j) {
      const int j = perm[new_j];
      for (int s = a_outer[j]; s < a_outer[j + 1]; ++s) {
        const int i = a_inner[s];
        if (i < j) continue;
        const int pi = inverse[static_cast<std::size_t>(i)], pj = inverse[static_cast<std::size_t>(j)];
        visit(std::min(pi, pj), std::max(pi, pj), s);
      }
    }
  };
  // triu(PAP'): column max, row min
  std::vector<int> upper_p(static_cast<std::size_t>(n) + 1, 0);
  for_each_entry([&](int, int high, int) { ++upper_p[static_cast<std::size_t>(high) + 1]; });
  for (int k = 0; k < n; ++k) upper_p[static_cast<std::size_t>(k) + 1] += upper_p[static_cast<std::size_t>(k)];
  const auto size = static_cast<std::size_t>(upper_p[static_cast<std::size_t>(n)]);
  std::vector<int> upper_i(size), upper_source(size);
  std::vector<int> next(upper_p.begin(), upper_p.end() - 1);
  for_each_entry([&](int low, int high, int position) {
    const auto k = static_cast<std::size_t>(next[static_cast<std::size_t>(high)]++);
    upper_i[k] = low;
    upper_source[k] = position;
  });
  if (!symbolic->is_super) {
    permuted_p = std::move(upper_p);
    permuted_i = std::move(upper_i);
    source = std::move(upper_source);
    return;
  }
  // tril(PAP'): its transpose, column by column of triu
  permuted_p.assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t k = 0; k < size; ++k) ++permuted_p[static_cast<std::size_t>(upper_i[k]) + 1];
  for (int k = 0; k < n; ++k) permuted_p[static_cast<std::size_t>(k) + 1] += permuted_p[static_cast<std::size_t>(k)];
  permuted_i.resize(size);
  source.resize(size);
  next.assign(permuted_p.begin(), permuted_p.end() - 1);
  for (int col = 0; col < n; ++col)
    for (int k = upper_p[static_cast<std::size_t>(col)]; k < upper_p[static_cast<std::size_t>(col) + 1]; ++k) {
      const auto to = static_cast<std::size_t>(next[static_cast<std::size_t>(upper_i[static_cast<std::size_t>(k)])]++);
      permuted_i[to] = col;
      source[to] = upper_source[static_cast<std::size_t>(k)];
    }
}

}  // namespace

// the factor of this instance, from a shared analysis; the workspace of
// cholmod_solve2 (solution, Y, E) lives as long as the factor and is reused
// by every solve
struct SparseCholesky::Impl {
  cholmod_common common;
  std::shared_ptr<const Analysis> analysis;  // null until an analysis succeeded
  cholmod_factor* factor = nullptr;
  // the analysis' permuted matrix with values of this factorisation
  cholmod_sparse permuted;
  std::vector<double> permuted_values;
  // for factorize_sum's symmetric part: the position in a's values of the
  // transpose of each analysis->source entry (empty until first needed)
  std::vector<int> permuted_transpose;
  mutable cholmod_dense* solution = nullptr;
  mutable cholmod_dense* workspace_y = nullptr;
  mutable cholmod_dense* workspace_e = nullptr;
  Eigen::VectorXd half;  // between a half solve's permutation and triangle

  Impl() {
    limit_numeric_threads();
    start_common(common);
  }
  ~Impl() {
    cholmod_free_dense(&solution, &common);
    cholmod_free_dense(&workspace_y, &common);
    cholmod_free_dense(&workspace_e, &common);
    cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  bool analysed(const SparseMatrix& a) const {
    return analysis && static_cast<Eigen::Index>(analysis->outer.size()) == a.outerSize() + 1 &&
           static_cast<Eigen::Index>(analysis->inner.size()) == a.nonZeros() &&
           std::equal(analysis->outer.begin(), analysis->outer.end(), a.outerIndexPtr()) &&
           std::equal(analysis->inner.begin(), analysis->inner.end(), a.innerIndexPtr());
  }
  void forget_analysis();
  void analyse(const SparseMatrix& a);
  void adopt(std::shared_ptr<const Analysis> analysed);
  void find_transposes();
  void gather(const SparseMatrix& a);
  void gather_sum(std::initializer_list<SparseCholesky::Term> terms, bool symmetric_part);
  void factorize_numeric();
  void check_factorization() const;
  struct SmallestPivot {
    double ratio = 1.0;
    int row = -1;  ///< of the matrix as given
  };
  SmallestPivot smallest_relative_pivot() const;
  /// x = the solution of CHOLMOD's system (CHOLMOD_A, _L, _Lt, _P, _Pt) for b
  void solve(int system, const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd& x);
};

SparseCholesky::SparseCholesky() : m_impl(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::Impl::forget_analysis() {
  cholmod_free_factor(&factor, &common);
  analysis.reset();
  permuted_values.clear();
  permuted_transpose.clear();
}

void SparseCholesky::Impl::analyse(const SparseMatrix& a) {
  forget_analysis();
  auto fresh = std::make_shared<Analysis>();
  fresh->analyse(a);
  adopt(std::move(fresh));
}

// a factor of the analysis' pattern to fill, and the permuted matrix's view
void SparseCholesky::Impl::adopt(std::shared_ptr<const Analysis> analysed) {
  factor = cholmod_copy_factor(analysed->symbolic, &common);
  if (!factor)
    throw SolverError("sparse Cholesky: copying an analysis failed (CHOLMOD status " + std::to_string(common.status) + ")");
  analysis = std::move(analysed);
  permuted_values.resize(analysis->source.size());
  std::memset(&permuted, 0, sizeof permuted);
  permuted.nrow = permuted.ncol = analysis->symbolic->n;
  permuted.nzmax = analysis->source.size();
  permuted.p = const_cast<int*>(analysis->permuted_p.data());
  permuted.i = const_cast<int*>(analysis->permuted_i.data());
  permuted.x = permuted_values.data();
  permuted.stype = factor->is_super ? -1 : 1;  // tril(PAP') or triu(PAP'), as CHOLMOD's transposes leave them
  permuted.itype = CHOLMOD_INT;
  permuted.xtype = CHOLMOD_REAL;
  permuted.dtype = CHOLMOD_DOUBLE;
  permuted.sorted = factor->is_super ? 1 : 0;
  permuted.packed = 1;
}

void SparseCholesky::Impl::find_transposes() {
  const std::vector<int>& source = analysis->source;
  const std::vector<int>& outer = analysis->outer;
  const std::vector<int>& inner = analysis->inner;
  permuted_transpose.resize(source.size());
  for (std::size_t k = 0; k < source.size(); ++k) {
    const int position = source[k];
    const int col = static_cast<int>(std::upper_bound(outer.begin(), outer.end(), position) - outer.begin()) - 1;
    const int row = inner[static_cast<std::size_t>(position)];
    const auto begin = inner.begin() + outer[static_cast<std::size_t>(row)];
    const auto end = inner.begin() + outer[static_cast<std::size_t>(row) + 1];
    const auto found = std::lower_bound(begin, end, col);
    if (found == end || *found != col) {
      permuted_transpose.clear();
      throw std::invalid_argument("SparseCholesky: the symmetric part of a matrix whose pattern is not symmetric");
    }
    permuted_transpose[k] = static_cast<int>(found - inner.begin());
  }
}

void SparseCholesky::Impl::gather(const SparseMatrix& a) {
  const double* values = a.valuePtr();
  const int* source = analysis->source.data();
  double* x = permuted_values.data();
  const std::size_t size = permuted_values.size();
  for (std::size_t k = 0; k < size; ++k) x[k] = values[source[k]];
}

void SparseCholesky::Impl::gather_sum(std::initializer_list<SparseCholesky::Term> terms, bool symmetric_part) {
  constexpr std::size_t max_terms = 4;
  if (terms.size() > max_terms) throw std::invalid_argument("SparseCholesky: factorize_sum takes at most 4 terms");
  double weights[max_terms];
  const double* values[max_terms];
  std::size_t num_terms = 0;
  for (const auto& term : terms) {
    weights[num_terms] = term.weight;
    values[num_terms++] = term.matrix.valuePtr();
  }
  // the sum at one position as a caller summing the matrices would: w0 a0 + w1 a1 + ...
  auto sum_at = [&](int position) {
    double sum = weights[0] * values[0][position];
    for (std::size_t j = 1; j < num_terms; ++j) sum += weights[j] * values[j][position];
    return sum;
  };
  const int* source = analysis->source.data();
  double* x = permuted_values.data();
  const std::size_t size = permuted_values.size();
  if (symmetric_part) {
    for (std::size_t k = 0; k < size; ++k) {
      const int position = source[k], transpose = permuted_transpose[k];
      x[k] = position == transpose ? sum_at(position) : 0.5 * (sum_at(position) + sum_at(transpose));
    }
  } else {
    for (std::size_t k = 0; k < size; ++k) x[k] = sum_at(source[k]);
  }
}

// what cholmod_factorize_p does for a symmetric matrix with a permutation,
// given the permuted matrix gathered (the common's final_asis is left true:
// no conversion afterwards)
void SparseCholesky::Impl::factorize_numeric() {
  double beta[2] = {0.0, 0.0};
  if (factor->is_super) {
    cholmod_super_numeric(&permuted, nullptr, beta, factor, &common);
  } else {
    common.status = CHOLMOD_OK;
    const int grow2 = common.grow2;
    factor->is_ll = common.final_ll ? 1 : 0;
    if (factor->xtype == CHOLMOD_PATTERN && common.final_pack) common.grow2 = 0;  // exactly the space needed
    cholmod_rowfac(&permuted, nullptr, beta, 0, factor->n, factor, &common);
    common.grow2 = grow2;
  }
}

void SparseCholesky::Impl::check_factorization() const {
  if (common.status < CHOLMOD_OK)
    throw SolverError("sparse Cholesky factorisation failed (CHOLMOD status " + std::to_string(common.status) + ")");
  if (common.status == CHOLMOD_NOT_POSDEF || factor->minor < factor->n)
    throw SolverError("sparse Cholesky factorisation failed: the matrix is not positive definite"
                      " (is the body held against every rigid motion?)");
  const SmallestPivot smallest = smallest_relative_pivot();
  require_regular_pivot(smallest.ratio, static_cast<long>(smallest.row));
}

// pivot j of the factor (L_jj^2 of LL', D_jj of LDL') against the permuted
// matrix's diagonal entry: the fraction of it that elimination left
SparseCholesky::Impl::SmallestPivot SparseCholesky::Impl::smallest_relative_pivot() const {
  const auto n = static_cast<int>(factor->n);
  std::vector<double> diagonal(static_cast<std::size_t>(n), 0.0);
  const std::vector<int>& p = analysis->permuted_p;
  const std::vector<int>& i = analysis->permuted_i;
  for (int col = 0; col < n; ++col)
    for (int k = p[static_cast<std::size_t>(col)]; k < p[static_cast<std::size_t>(col) + 1]; ++k)
      if (i[static_cast<std::size_t>(k)] == col) diagonal[static_cast<std::size_t>(col)] = permuted_values[static_cast<std::size_t>(k)];
  const auto* x = static_cast<const double*>(factor->x);
  SmallestPivot smallest;
  auto visit = [&](int col, double pivot) {
    const double entry = diagonal[static_cast<std::size_t>(col)];
    const double ratio = entry > 0.0 ? pivot / entry : 1.0;
    if (ratio < smallest.ratio) smallest = {ratio, static_cast<const int*>(factor->Perm)[col]};
  };
  if (factor->is_super) {
    const auto* super = static_cast<const int*>(factor->super);
    const auto* pi = static_cast<const int*>(factor->pi);
    const auto* px = static_cast<const int*>(factor->px);
    for (std::size_t s = 0; s < factor->nsuper; ++s) {
      const int num_rows = pi[s + 1] - pi[s];
      for (int col = super[s]; col < super[s + 1]; ++col) {
        const double l = x[px[s] + (col - super[s]) * num_rows + (col - super[s])];
        visit(col, l * l);
      }
    }
  } else {
    const auto* column = static_cast<const int*>(factor->p);
    for (int col = 0; col < n; ++col) {
      // the diagonal comes first in each column; an LDL' factor may take a
      // regular indefinite matrix (CVODE's Newton matrices may be): |D_jj|
      const double d = x[column[col]];
      visit(col, factor->is_ll ? d * d : std::abs(d));
    }
  }
  return smallest;
}

void SparseCholesky::take_analysis(const SparseCholesky& analysed) {
  const Impl& other = *analysed.m_impl;
  if (!other.analysis) throw std::logic_error("SparseCholesky: take_analysis from one without an analysis");
  Impl& impl = *m_impl;
  impl.forget_analysis();
  impl.adopt(other.analysis);
  impl.permuted_transpose = other.permuted_transpose;
}

void SparseCholesky::factorize(const SparseMatrix& a) {
  if (!a.isCompressed() || a.rows() != a.cols()) throw std::invalid_argument("SparseCholesky: a square compressed matrix");
  Impl& impl = *m_impl;
  if (!impl.analysed(a)) impl.analyse(a);
  ++m_num_factorizations;
  impl.gather(a);
  impl.factorize_numeric();
  impl.check_factorization();
}

void SparseCholesky::factorize_sum(std::initializer_list<Term> terms, bool symmetric_part) {
  if (terms.size() == 0) throw std::invalid_argument("SparseCholesky: factorize_sum of no terms");
  const SparseMatrix& a = terms.begin()->matrix;
  if (!a.isCompressed() || a.rows() != a.cols()) throw std::invalid_argument("SparseCholesky: a square compressed matrix");
  for (const auto& term : terms)
    if (!term.matrix.isCompressed() || term.matrix.rows() != a.rows() || term.matrix.cols() != a.cols() ||
        term.matrix.nonZeros() != a.nonZeros())
      throw std::invalid_argument("SparseCholesky: factorize_sum of matrices of different patterns");
  Impl& impl = *m_impl;
  if (!impl.analysed(a)) impl.analyse(a);
  if (symmetric_part && impl.permuted_transpose.empty()) impl.find_transposes();
  ++m_num_factorizations;
  impl.gather_sum(terms, symmetric_part);
  impl.factorize_numeric();
  impl.check_factorization();
}

void SparseCholesky::Impl::solve(int system, const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd& x) {
  if (!factor || b.size() != static_cast<Eigen::Index>(factor->n))
    throw std::logic_error("SparseCholesky: solve without a matching factorisation");
  cholmod_dense rhs;
  std::memset(&rhs, 0, sizeof rhs);
  rhs.nrow = rhs.nzmax = rhs.d = static_cast<size_t>(b.size());
  rhs.ncol = 1;
  rhs.x = const_cast<double*>(b.data());
  rhs.xtype = CHOLMOD_REAL;
  rhs.dtype = CHOLMOD_DOUBLE;
  if (!cholmod_solve2(system, factor, &rhs, nullptr, &solution, nullptr, &workspace_y, &workspace_e, &common))
    throw SolverError("sparse Cholesky solve failed (CHOLMOD status " + std::to_string(common.status) + ")");
  if (x.size() != b.size()) x.resize(b.size());
  std::memcpy(x.data(), solution->x, sizeof(double) * static_cast<std::size_t>(b.size()));
}

void SparseCholesky::solve_in_place(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd& x) const {
  m_impl->solve(CHOLMOD_A, b, x);
}

void SparseCholesky::solve_half_in_place(bool transposed, const Eigen::Ref<const Eigen::VectorXd>& b,
                                         Eigen::VectorXd& x) const {
  Impl& impl = *m_impl;
  if (!is_ll()) throw std::logic_error("SparseCholesky: a half solve needs an LL^T factorisation");
  // CHOLMOD's L and L^T solves leave the fill-reducing permutation P to the caller
  if (transposed) {
    impl.solve(CHOLMOD_Lt, b, impl.half);
    impl.solve(CHOLMOD_Pt, impl.half, x);
  } else {
    impl.solve(CHOLMOD_P, b, impl.half);
    impl.solve(CHOLMOD_L, impl.half, x);
  }
}

bool SparseCholesky::is_ll() const { return m_impl->factor && m_impl->factor->xtype == CHOLMOD_REAL && m_impl->factor->is_ll; }

bool SparseCholesky::supernodal() const { return m_impl->factor && m_impl->factor->is_super; }

double SparseCholesky::pivot_ratio() const {
  const cholmod_factor* factor = m_impl->factor;
  if (!factor || factor->xtype != CHOLMOD_REAL) throw std::logic_error("SparseCholesky: pivot_ratio without a factorisation");
  const double* x = static_cast<const double*>(factor->x);
  double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
  auto pivot = [&](double value) {
    smallest = std::min(smallest, value);
    largest = std::max(largest, std::abs(value));
  };
  if (factor->is_super) {
    // each supernode is a dense column-major block, its diagonal on top
    const auto* super = static_cast<const int*>(factor->super);
    const auto* row_start = static_cast<const int*>(factor->pi);
    const auto* value_start = static_cast<const int*>(factor->px);
    for (std::size_t s = 0; s < factor->nsuper; ++s) {
      const long rows = row_start[s + 1] - row_start[s], columns = super[s + 1] - super[s];
      for (long j = 0; j < columns; ++j) {
        const double diagonal = x[value_start[s] + j * rows + j];
        pivot(diagonal * diagonal);
      }
    }
  } else {
    // column k starts with its diagonal (L's in LL^T, D's in LDL^T)
    const auto* column_start = static_cast<const int*>(factor->p);
    for (std::size_t k = 0; k < factor->n; ++k) {
      const double diagonal = x[column_start[k]];
      pivot(factor->is_ll ? diagonal * diagonal : diagonal);
    }
  }
  return largest > 0.0 ? smallest / largest : 0.0;
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd x(b.size());
  solve_in_place(b, x);
  return x;
}

}  // namespace myofem::solve
