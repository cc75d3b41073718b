#include "cage/section_sampling.hpp"

#include <Eigen/Eigenvalues>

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

PlaneGrid adaptive_grid(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                        const Eigen::Vector2d& lower, const Eigen::Vector2d& upper) {
  const Eigen::Vector2d size = (upper - lower).cwiseMax(1e-300);
  const double longest = size.maxCoeff(), shortest = size.minCoeff();
  double cell = std::min(longest / 16.0, shortest / 6.0);
  cell = std::max(cell, longest / 160.0);
  return grid_over(origin, u, v, lower, upper, static_cast<int>(std::ceil(longest / cell - 1e-9)));
}

PlaneGrid anchored_grid(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
                        const Eigen::Vector2d& half, double cell) {
  PlaneGrid grid;
  grid.origin = origin;
  grid.u = u;
  grid.v = v;
  grid.cell = cell;
  const int ku = std::max(1, static_cast<int>(std::ceil(half[0] / cell - 1e-9)));
  const int kv = std::max(1, static_cast<int>(std::ceil(half[1] / cell - 1e-9)));
  grid.num_u = 2 * ku;
  grid.num_v = 2 * kv;
  grid.u0 = -ku * cell;
  grid.v0 = -kv * cell;
  return grid;
}

std::vector<char> inside_cells(const WindingNumber& winding, const PlaneGrid& grid) {
  std::vector<char> inside(static_cast<std::size_t>(grid.num_u) * grid.num_v, 0);
  for (int j = 0; j < grid.num_v; ++j)
    for (int i = 0; i < grid.num_u; ++i) {
      const double w = winding(grid.point(i, j));
      inside[i + grid.num_u * j] = w > 0.5 ? static_cast<char>(std::clamp(std::lround(w), 1L, 100L)) : 0;
    }
  return inside;
}

std::vector<char> connected_part(const std::vector<char>& inside, const PlaneGrid& grid, const Eigen::Vector2d& seed) {
  // label the 8-connected parts
  std::vector<int> label(inside.size(), -1);
  std::vector<std::vector<int>> parts;
  for (std::size_t start = 0; start < inside.size(); ++start) {
    if (!inside[start] || label[start] >= 0) continue;
    const int id = static_cast<int>(parts.size());
    parts.emplace_back();
    std::vector<int> stack{static_cast<int>(start)};
    label[start] = id;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      parts[id].push_back(c);
      const int i = c % grid.num_u, j = c / grid.num_u;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int ni = i + di, nj = j + dj;
          if (ni < 0 || nj < 0 || ni >= grid.num_u || nj >= grid.num_v) continue;
          const int n = ni + grid.num_u * nj;
          if (inside[n] && label[n] < 0) {
            label[n] = id;
            stack.push_back(n);
          }
        }
    }
  }
  std::vector<char> out(inside.size(), 0);
  if (parts.empty()) return out;
  // each part's centroid and radius; the seed's part is the one with the cell nearest it
  std::vector<Eigen::Vector2d> centre(parts.size(), Eigen::Vector2d::Zero());
  std::vector<double> radius(parts.size(), 0.0);
  int seed_part = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < parts.size(); ++p) {
    for (int c : parts[p]) {
      const Eigen::Vector2d x = grid.centre(c % grid.num_u, c / grid.num_u);
      centre[p] += x;
      if ((x - seed).squaredNorm() < nearest) {
        nearest = (x - seed).squaredNorm();
        seed_part = static_cast<int>(p);
      }
    }
    centre[p] /= static_cast<double>(parts[p].size());
    for (int c : parts[p])
      radius[p] = std::max(radius[p], (grid.centre(c % grid.num_u, c / grid.num_u) - centre[p]).norm() + 0.5 * grid.cell);
  }
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const double gap = (centre[p] - centre[seed_part]).norm() - radius[p] - radius[seed_part];
    if (static_cast<int>(p) != seed_part && gap > 2.0 * radius[seed_part]) continue;
    for (int c : parts[p]) out[c] = inside[c];
  }
  return out;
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
      m.covered_cells += inside[i + grid.num_u * j];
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
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(m.covariance);
  m.major_axis = solver.eigenvectors().col(1).normalized();
  const Eigen::Vector2d minor_axis(-m.major_axis[1], m.major_axis[0]);
  const double half_diagonal = std::sqrt(0.5) * grid.cell;
  for (int j = 0; j < grid.num_v; ++j)
    for (int i = 0; i < grid.num_u; ++i)
      if (inside[i + grid.num_u * j]) {
        const Eigen::Vector2d d = grid.centre(i, j) - m.centroid;
        m.radius = std::max(m.radius, d.norm() + half_diagonal);
        m.major_extent = std::max(m.major_extent, std::abs(d.dot(m.major_axis)) + half_diagonal);
        m.minor_extent = std::max(m.minor_extent, std::abs(d.dot(minor_axis)) + half_diagonal);
      }
  return m;
}

}  // namespace myofem::cage
