#include "cage/consistent_orientation.hpp"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <tuple>

namespace myofem::cage {

namespace {

/// One triangle's use of an undirected edge.
struct EdgeUse {
  std::uint64_t key;  ///< min * n + max
  int triangle;
  bool forward;       ///< the triangle runs it from min to max
  bool operator<(const EdgeUse& other) const {
    return std::tie(key, triangle) < std::tie(other.key, other.triangle);
  }
};

}  // namespace

Orientation orient_consistently(embed::SurfaceTriangles& triangles, int num_vertices) {
  const int n = static_cast<int>(triangles.rows());
  std::vector<EdgeUse> uses;
  uses.reserve(3 * static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(t, k), b = triangles(t, (k + 1) % 3);
      const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
      uses.push_back({lo * static_cast<std::uint64_t>(num_vertices) + hi, t, a < b});
    }
  std::sort(uses.begin(), uses.end());

  // neighbours across manifold edges, with whether they run it the same way
  struct Neighbour {
    int triangle;
    bool same_direction;
  };
  std::vector<std::vector<Neighbour>> neighbours(n);
  Orientation out;
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i == 2) {
      const bool same = uses[i].forward == uses[i + 1].forward;
      neighbours[uses[i].triangle].push_back({uses[i + 1].triangle, same});
      neighbours[uses[i + 1].triangle].push_back({uses[i].triangle, same});
    } else if (j - i > 2) {
      ++out.num_nonmanifold_edges;
    }
    i = j;
  }

  out.piece.assign(n, -1);
  std::vector<char> flipped(n, 0);
  std::deque<int> queue;
  for (int start = 0; start < n; ++start) {
    if (out.piece[start] >= 0) continue;
    const int piece = out.num_pieces++;
    out.piece[start] = piece;
    queue.push_back(start);
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop_front();
      for (const Neighbour& nb : neighbours[t]) {
        // consistent when, after the flips, they run the edge in opposite directions
        const bool needs_flip = (flipped[t] != 0) != nb.same_direction;
        if (out.piece[nb.triangle] < 0) {
          out.piece[nb.triangle] = piece;
          flipped[nb.triangle] = needs_flip ? 1 : 0;
          queue.push_back(nb.triangle);
        } else if ((flipped[nb.triangle] != 0) != needs_flip && nb.triangle > t) {
          ++out.num_conflicts;
        }
      }
    }
  }
  for (int t = 0; t < n; ++t)
    if (flipped[t]) {
      std::swap(triangles(t, 1), triangles(t, 2));
      ++out.num_flipped;
    }
  return out;
}

void flip_piece(embed::SurfaceTriangles& triangles, const Orientation& orientation, int piece) {
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    if (orientation.piece[static_cast<std::size_t>(t)] == piece) std::swap(triangles(t, 1), triangles(t, 2));
}

}  // namespace myofem::cage
