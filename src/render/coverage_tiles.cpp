#include "render/coverage_tiles.hpp"

#include <algorithm>
#include <cmath>

namespace myofem::render {

CoverageTiles::CoverageTiles(const Eigen::Matrix4d& camera_matrix, int width, int height)
    : m_matrix(camera_matrix),
      m_width(width),
      m_height(height),
      m_columns((width + tile_size - 1) / tile_size),
      m_rows((height + tile_size - 1) / tile_size),
      m_covered(static_cast<std::size_t>(m_columns) * m_rows, 0) {}

bool CoverageTiles::project(const float* position, Eigen::Vector2d& pixel) const {
  const Eigen::Vector4d clip = m_matrix * Eigen::Vector4d(position[0], position[1], position[2], 1.0);
  if (!(clip.w() > 1e-9)) return false;
  pixel = {0.5 * (clip.x() / clip.w() + 1.0) * m_width, 0.5 * (clip.y() / clip.w() + 1.0) * m_height};
  return true;
}

void CoverageTiles::mark(double x0, double y0, double x1, double y1) {
  const int c0 = std::clamp(static_cast<int>(std::floor((x0 - margin) / tile_size)), 0, m_columns - 1);
  const int c1 = std::clamp(static_cast<int>(std::floor((x1 + margin) / tile_size)), 0, m_columns - 1);
  const int r0 = std::clamp(static_cast<int>(std::floor((y0 - margin) / tile_size)), 0, m_rows - 1);
  const int r1 = std::clamp(static_cast<int>(std::floor((y1 + margin) / tile_size)), 0, m_rows - 1);
  if (x1 + margin < 0.0 || y1 + margin < 0.0 || x0 - margin > m_width || y0 - margin > m_height) return;
  for (int r = r0; r <= r1; ++r)
    std::fill(m_covered.begin() + static_cast<std::ptrdiff_t>(r) * m_columns + c0,
              m_covered.begin() + static_cast<std::ptrdiff_t>(r) * m_columns + c1 + 1, 1);
}

void CoverageTiles::add_triangles(const std::vector<float>& vertices, std::size_t num_vertices, std::size_t stride,
                                  const std::vector<std::uint32_t>& indices, std::size_t num_indices) {
  m_projected.resize(num_vertices);
  m_valid.resize(num_vertices);
  for (std::size_t v = 0; v < num_vertices; ++v) m_valid[v] = project(vertices.data() + stride * v, m_projected[v]);
  for (std::size_t corner = 0; corner + 2 < num_indices; corner += 3) {
    const std::uint32_t a = indices[corner], b = indices[corner + 1], c = indices[corner + 2];
    if (!m_valid[a] || !m_valid[b] || !m_valid[c]) {
      cover_everything();
      return;
    }
    const Eigen::Vector2d low = m_projected[a].cwiseMin(m_projected[b]).cwiseMin(m_projected[c]);
    const Eigen::Vector2d high = m_projected[a].cwiseMax(m_projected[b]).cwiseMax(m_projected[c]);
    mark(low.x(), low.y(), high.x(), high.y());
  }
}

void CoverageTiles::add_segments(const std::vector<float>& points) {
  for (std::size_t start = 0; start + 5 < points.size(); start += 6) {
    Eigen::Vector2d a, b;
    if (!project(points.data() + start, a) || !project(points.data() + start + 3, b)) {
      cover_everything();
      return;
    }
    mark(std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()), std::max(a.y(), b.y()));
  }
}

void CoverageTiles::cover_everything() { std::fill(m_covered.begin(), m_covered.end(), 1); }

std::vector<PixelRect> CoverageTiles::runs() const {
  std::vector<PixelRect> out;
  for (int r = 0; r < m_rows; ++r)
    for (int c = 0; c < m_columns;) {
      if (!m_covered[static_cast<std::size_t>(r) * m_columns + c]) {
        ++c;
        continue;
      }
      const int first = c;
      while (c < m_columns && m_covered[static_cast<std::size_t>(r) * m_columns + c]) ++c;
      const int x = first * tile_size, y = r * tile_size;
      out.push_back({x, y, std::min(c * tile_size, m_width) - x, std::min(y + tile_size, m_height) - y});
    }
  return out;
}

PixelRect CoverageTiles::bounds(const std::vector<PixelRect>& runs) {
  if (runs.empty()) return {};
  int x0 = runs.front().x, y0 = runs.front().y, x1 = x0, y1 = y0;
  for (const PixelRect& r : runs) {
    x0 = std::min(x0, r.x), y0 = std::min(y0, r.y);
    x1 = std::max(x1, r.x + r.width), y1 = std::max(y1, r.y + r.height);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace myofem::render
