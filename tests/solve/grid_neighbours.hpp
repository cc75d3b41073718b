#pragma once
// The test matrices' sparsity: the nodes of an n^3 grid, each coupled to
// its 26 neighbours.

namespace myofem::testing {

/// Calls couple(p, q) once for every pair of neighbouring grid nodes p <= q
/// (p == q included), p and q numbered x fastest, then y, then z.
template <class Couple>
void for_each_grid_neighbour(int n, Couple couple) {
  auto index = [n](int x, int y, int z) { return (z * n + y) * n + x; };
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int a = x + dx, b = y + dy, c = z + dz;
              if (a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n) continue;
              const int p = index(x, y, z), q = index(a, b, c);
              if (p <= q) couple(p, q);
            }
}

}  // namespace myofem::testing
