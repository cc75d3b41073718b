#include "solve/compressed_pattern.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <stdexcept>

namespace myofem::solve {

namespace {

// splitmix64's finaliser: summed over a column's rows, a key that does not
// depend on their order and rarely collides
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

CompressedPattern compress_pattern(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& a) {
  if (a.rows() != a.cols() || !a.isCompressed()) throw std::invalid_argument("compress_pattern: a square compressed matrix");
  const int n = static_cast<int>(a.rows());
  const int* outer = a.outerIndexPtr();
  const int* inner = a.innerIndexPtr();
  // the symmetric adjacency of the lower triangle, without the diagonal; each
  // list comes out sorted (columns before j fill j's list in order, then j's
  // own rows)
  std::vector<int> start(static_cast<std::size_t>(n) + 1, 0);
  for (int j = 0; j < n; ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k)
      if (inner[k] > j) ++start[static_cast<std::size_t>(j) + 1], ++start[static_cast<std::size_t>(inner[k]) + 1];
  for (int v = 0; v < n; ++v) start[static_cast<std::size_t>(v) + 1] += start[static_cast<std::size_t>(v)];
  std::vector<int> adjacent(static_cast<std::size_t>(start[static_cast<std::size_t>(n)]));
  std::vector<int> next(start.begin(), start.end() - 1);
  for (int j = 0; j < n; ++j)
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int i = inner[k];
      if (i <= j) continue;
      adjacent[static_cast<std::size_t>(next[static_cast<std::size_t>(j)]++)] = i;
      adjacent[static_cast<std::size_t>(next[static_cast<std::size_t>(i)]++)] = j;
    }
  auto degree = [&](int v) { return start[static_cast<std::size_t>(v) + 1] - start[static_cast<std::size_t>(v)]; };

  // equal closed neighbourhoods have equal degrees and keys: sort by both,
  // then compare the candidates' patterns exactly
  std::vector<std::uint64_t> key(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v) {
    std::uint64_t sum = mix(static_cast<std::uint64_t>(v));
    for (int k = start[static_cast<std::size_t>(v)]; k < start[static_cast<std::size_t>(v) + 1]; ++k)
      sum += mix(static_cast<std::uint64_t>(adjacent[static_cast<std::size_t>(k)]));
    key[static_cast<std::size_t>(v)] = sum;
  }
  std::vector<int> by_key(static_cast<std::size_t>(n));
  std::iota(by_key.begin(), by_key.end(), 0);
  std::sort(by_key.begin(), by_key.end(), [&](int u, int v) {
    if (degree(u) != degree(v)) return degree(u) < degree(v);
    if (key[static_cast<std::size_t>(u)] != key[static_cast<std::size_t>(v)])
      return key[static_cast<std::size_t>(u)] < key[static_cast<std::size_t>(v)];
    return u < v;
  });
  std::vector<int> representative(static_cast<std::size_t>(n), -1), mark(static_cast<std::size_t>(n), -1);
  for (std::size_t group = 0; group < by_key.size();) {
    std::size_t end = group + 1;
    while (end < by_key.size() && degree(by_key[end]) == degree(by_key[group]) &&
           key[static_cast<std::size_t>(by_key[end])] == key[static_cast<std::size_t>(by_key[group])])
      ++end;
    for (std::size_t r = group; r + 1 < end; ++r) {
      const int u = by_key[r];
      if (representative[static_cast<std::size_t>(u)] >= 0) continue;
      representative[static_cast<std::size_t>(u)] = u;
      mark[static_cast<std::size_t>(u)] = u;
      for (int k = start[static_cast<std::size_t>(u)]; k < start[static_cast<std::size_t>(u) + 1]; ++k)
        mark[static_cast<std::size_t>(adjacent[static_cast<std::size_t>(k)])] = u;
      for (std::size_t c = r + 1; c < end; ++c) {
        const int v = by_key[c];
        if (representative[static_cast<std::size_t>(v)] >= 0 || mark[static_cast<std::size_t>(v)] != u) continue;
        bool same = true;
        for (int k = start[static_cast<std::size_t>(v)]; same && k < start[static_cast<std::size_t>(v) + 1]; ++k)
          same = mark[static_cast<std::size_t>(adjacent[static_cast<std::size_t>(k)])] == u;
        if (same) representative[static_cast<std::size_t>(v)] = u;
      }
    }
    group = end;
  }

  // supervariables numbered by their first members
  CompressedPattern result;
  std::vector<int> number_of(static_cast<std::size_t>(n), -1), super_of(static_cast<std::size_t>(n));
  int count = 0;
  for (int v = 0; v < n; ++v) {
    int& rep = representative[static_cast<std::size_t>(v)];
    if (rep < 0) rep = v;
    int& number = number_of[static_cast<std::size_t>(rep)];
    if (number < 0) number = count++;
    super_of[static_cast<std::size_t>(v)] = number;
  }
  result.member_start.assign(static_cast<std::size_t>(count) + 1, 0);
  for (int v = 0; v < n; ++v) ++result.member_start[static_cast<std::size_t>(super_of[static_cast<std::size_t>(v)]) + 1];
  for (int s = 0; s < count; ++s)
    result.member_start[static_cast<std::size_t>(s) + 1] += result.member_start[static_cast<std::size_t>(s)];
  result.members.resize(static_cast<std::size_t>(n));
  next.assign(result.member_start.begin(), result.member_start.end() - 1);
  for (int v = 0; v < n; ++v)
    result.members[static_cast<std::size_t>(next[static_cast<std::size_t>(super_of[static_cast<std::size_t>(v)])]++)] = v;

  // the compressed graph: a member's neighbours name all of its
  // supervariable's
  result.lower_outer.assign(static_cast<std::size_t>(count) + 1, 0);
  std::fill(mark.begin(), mark.end(), -1);
  std::vector<int> column;
  for (int s = 0; s < count; ++s) {
    const int u = result.members[static_cast<std::size_t>(result.member_start[static_cast<std::size_t>(s)])];
    column.assign(1, s);
    for (int k = start[static_cast<std::size_t>(u)]; k < start[static_cast<std::size_t>(u) + 1]; ++k) {
      const int t = super_of[static_cast<std::size_t>(adjacent[static_cast<std::size_t>(k)])];
      if (t > s && mark[static_cast<std::size_t>(t)] != s) {
        mark[static_cast<std::size_t>(t)] = s;
        column.push_back(t);
      }
    }
    std::sort(column.begin() + 1, column.end());
    result.lower_inner.insert(result.lower_inner.end(), column.begin(), column.end());
    result.lower_outer[static_cast<std::size_t>(s) + 1] = static_cast<int>(result.lower_inner.size());
  }
  return result;
}

std::vector<int> expand_ordering(const CompressedPattern& pattern, const std::vector<int>& compressed_order) {
  if (static_cast<int>(compressed_order.size()) != pattern.size())
    throw std::invalid_argument("expand_ordering: an ordering of another compressed graph");
  std::vector<int> order;
  order.reserve(pattern.members.size());
  for (int s : compressed_order) {
    if (s < 0 || s >= pattern.size()) throw std::invalid_argument("expand_ordering: not a permutation");
    order.insert(order.end(), pattern.members.begin() + pattern.member_start[static_cast<std::size_t>(s)],
                 pattern.members.begin() + pattern.member_start[static_cast<std::size_t>(s) + 1]);
  }
  return order;
}

}  // namespace myofem::solve
