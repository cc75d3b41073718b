#include "cage/section_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace myofem::cage {

PlaneGrid grid_over(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                    const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, int cells_across) {
  PlaneGrid grid;
  grid.origin = origin;
  grid.u = u;
  grid.v = v;
  const Eigen::Vector2d size = (upper - lower).cwiseMax(0.0);
  const double longest = std::max(size.maxCoeff(), 1e-300);
  grid.cell = longest / std::max(cells_across, 1);
  grid.num_u = std::max(1, static_cast<int>(std::ceil(size[0] / grid.cell - 1e-9)));
  grid.num_v = std::max(1, static_cast<int>(std::ceil(size[1] / grid.cell - 1e-9)));
  // centre the cells on the rectangle
  const Eigen::Vector2d middle = 0.5 * (lower + upper);
  grid.u0 = middle[0] - 0.5 * grid.num_u * grid.cell;
  grid.v0 = middle[1] - 0.5 * grid.num_v * grid.cell;
  return grid;
}

std::vector<char> inside_cells(const WindingNumber& winding, const PlaneGrid& grid) {
  std::vector<char> inside(static_cast<std::size_t>(grid.num_u) * grid.num_v, 0);
  for (int j = 0; j < grid.num_v; ++j)
    for (int i = 0; i < grid.num_u; ++i) inside[i + grid.num_u * j] = winding.inside(grid.point(i, j)) ? 1 : 0;
  return inside;
}

std::vector<char> connected_part(const std::vector<char>& inside, const PlaneGrid& grid, const Eigen::Vector2d& seed) {
  std::vector<char> part(inside.size(), 0);
  int start = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < grid.num_v; ++j)
    for (int i = 0; i < grid.num_u; ++i) {
      if (!inside[i + grid.num_u * j]) continue;
      const double d = (grid.centre(i, j) - seed).squaredNorm();
      if (d < best) {
        best = d;
        start = i + grid.num_u * j;
      }
    }
  if (start < 0) return part;
  std::vector<int> stack{start};
  part[start] = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    const int i = c % grid.num_u, j = c / grid.num_u;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int ni = i + di, nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= grid.num_u || nj >= grid.num_v) continue;
        const int n = ni + grid.num_u * nj;
        if (inside[n] && !part[n]) {
          part[n] = 1;
          stack.push_back(n);
        }
      }
  }
  return part;
}

SectionMoments section_moments(const std::vector<char>& inside, const PlaneGrid& grid) {
  SectionMoments m;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int j = 0; j < grid.num_v; ++j)
    for (int i = 0; i < grid.num_u; ++i) {
      if (!inside[i + grid.num_u * j]) continue;
      const Eigen::Vector2d c = grid.centre(i, j);
      ++m.num_cells;
      sum += c;
      second += c * c.transpose();
    }
  if (m.num_cells == 0) return m;
  const double cell_area = grid.cell * grid.cell;
  m.area = m.num_cells * cell_area;
  m.centroid = sum / m.num_cells;
  // each cell a uniform square: its own second moment cell^2 / 12 per axis
  m.covariance = second / m.num_cells - m.centroid * m.centroid.transpose() +
                 Eigen::Matrix2d::Identity() * (cell_area / 12.0);
  const double half_diagonal = std::sqrt(0.5) * grid.cell;
  for (int j = 0; j < grid.num_v; ++j)
    for (int i = 0; i < grid.num_u; ++i)
      if (inside[i + grid.num_u * j])
        m.radius = std::max(m.radius, (grid.centre(i, j) - m.centroid).norm() + half_diagonal);
  return m;
}

}  // namespace myofem::cage
