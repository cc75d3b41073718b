#include "cage/level_points.hpp"

#include <algorithm>
#include <cmath>

namespace myofem::cage {

LevelPoints level_points(const std::vector<Eigen::Vector3d>& tube, const embed::SurfaceTriangles& triangles, double lo,
                         double hi, int num_levels, double window) {
  LevelPoints out;
  const double spacing = (hi - lo) / (num_levels - 1);
  for (int j = 0; j < num_levels; ++j) out.level_s.push_back(lo + j * spacing);
  out.points.resize(static_cast<std::size_t>(num_levels));
  out.sections.resize(static_cast<std::size_t>(num_levels));
  for (const Eigen::Vector3d& t : tube) {
    const double at = (t[0] - lo) / spacing;
    const int first = std::max(0, static_cast<int>(std::ceil(at - window)));
    const int last = std::min(num_levels - 1, static_cast<int>(std::floor(at + window)));
    for (int j = first; j <= last; ++j) out.points[static_cast<std::size_t>(j)].emplace_back(t[1], t[2]);
  }
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = triangles(t, k), b = triangles(t, (k + 1) % 3);
      if (a > b) continue;  // each edge once (twice where the surface is open)
      const Eigen::Vector3d& ta = tube[static_cast<std::size_t>(a)];
      const Eigen::Vector3d& tb = tube[static_cast<std::size_t>(b)];
      if (!(tb[0] != ta[0])) continue;
      const double from = (std::min(ta[0], tb[0]) - lo) / spacing, to = (std::max(ta[0], tb[0]) - lo) / spacing;
      const int first = std::max(0, static_cast<int>(std::ceil(from)));
      const int last = std::min(num_levels - 1, static_cast<int>(std::floor(to)));
      for (int j = first; j <= last; ++j) {
        const double f = (out.level_s[static_cast<std::size_t>(j)] - ta[0]) / (tb[0] - ta[0]);
        const Eigen::Vector2d crossing = (1.0 - f) * ta.tail<2>() + f * tb.tail<2>();
        out.points[static_cast<std::size_t>(j)].push_back(crossing);
        out.sections[static_cast<std::size_t>(j)].push_back(crossing);
      }
    }
  return out;
}

std::vector<Eigen::Vector2d> least_half_extents(const LevelPoints& levels, double fraction, double max_slope) {
  const std::size_t n = levels.points.size();
  std::vector<Eigen::Vector2d> half(n, Eigen::Vector2d::Zero());
  Eigen::Vector2d widest = Eigen::Vector2d::Zero();
  for (std::size_t j = 0; j < n; ++j) {
    if (levels.points[j].empty()) continue;
    Eigen::Vector2d lower = Eigen::Vector2d::Constant(INFINITY), upper = -lower;
    for (const auto& p : levels.points[j]) {
      lower = lower.cwiseMin(p);
      upper = upper.cwiseMax(p);
    }
    half[j] = 0.5 * (upper - lower);
    widest = widest.cwiseMax(half[j]);
  }
  std::vector<Eigen::Vector2d> least(n, fraction * widest);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const double drop = max_slope * std::abs(levels.level_s[i] - levels.level_s[j]);
      least[j] = least[j].cwiseMax((half[i] - Eigen::Vector2d::Constant(drop)).cwiseMax(0.0));
    }
  return least;
}

}  // namespace myofem::cage
