#include "render/pixel_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace myofem::render {

void PixelBounds::add(const std::vector<float>& points, std::size_t num_points, std::size_t stride) {
  for (std::size_t point = 0; point < num_points && !m_whole; ++point) {
    const float* position = points.data() + stride * point;
    const Eigen::Vector4d clip = m_matrix * Eigen::Vector4d(position[0], position[1], position[2], 1.0);
    if (!(clip.w() > 1e-9)) {
      m_whole = true;
      return;
    }
    const double x = 0.5 * (clip.x() / clip.w() + 1.0) * m_width;
    const double y = 0.5 * (clip.y() / clip.w() + 1.0) * m_height;
    m_low = m_low.cwiseMin(Eigen::Vector2d(x, y));
    m_high = m_high.cwiseMax(Eigen::Vector2d(x, y));
  }
}

PixelRect PixelBounds::rect() const {
  if (m_whole) return {0, 0, m_width, m_height};
  if (!(m_high.x() >= m_low.x() && m_high.y() >= m_low.y())) return {};
  const double x0 = std::clamp(std::floor(m_low.x()) - scissor_margin, 0.0, static_cast<double>(m_width));
  const double y0 = std::clamp(std::floor(m_low.y()) - scissor_margin, 0.0, static_cast<double>(m_height));
  const double x1 = std::clamp(std::ceil(m_high.x()) + scissor_margin, 0.0, static_cast<double>(m_width));
  const double y1 = std::clamp(std::ceil(m_high.y()) + scissor_margin, 0.0, static_cast<double>(m_height));
  return {static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1 - x0), static_cast<int>(y1 - y0)};
}

}  // namespace myofem::render
