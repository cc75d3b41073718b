#include "render/canvas.hpp"

#include <algorithm>
#include <cmath>

namespace myofem::render {

void Canvas::blend(int x, int y, const Eigen::Vector3f& color, float coverage) {
  if (x < 0 || y < 0 || x >= m_image.width || y >= m_image.height) return;
  const float alpha = std::clamp(coverage, 0.0f, 1.0f);
  if (alpha <= 0.0f) return;
  std::uint8_t* rgb = m_image.pixels.data() + 3 * (static_cast<std::size_t>(y) * m_image.width + x);
  for (int c = 0; c < 3; ++c) {
    const float target = 255.0f * std::clamp(color[c], 0.0f, 1.0f);
    const float mixed = (1.0f - alpha) * static_cast<float>(rgb[c]) + alpha * target;
    rgb[c] = static_cast<std::uint8_t>(std::lround(std::clamp(mixed, 0.0f, 255.0f)));
  }
}

void Canvas::fill(const PixelBox& box, const Eigen::Vector3f& color, float opacity) {
  const int x0 = std::max(box.x, 0), x1 = std::min(box.right(), m_image.width);
  const int y0 = std::max(box.y, 0), y1 = std::min(box.bottom(), m_image.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) blend(x, y, color, opacity);
}

void Canvas::outline(const PixelBox& box, const Eigen::Vector3f& color, float opacity) {
  if (box.width <= 0 || box.height <= 0) return;
  fill({box.x, box.y, box.width, 1}, color, opacity);
  if (box.height > 1) fill({box.x, box.bottom() - 1, box.width, 1}, color, opacity);
  if (box.height > 2) {
    fill({box.x, box.y + 1, 1, box.height - 2}, color, opacity);
    if (box.width > 1) fill({box.right() - 1, box.y + 1, 1, box.height - 2}, color, opacity);
  }
}

void Canvas::line(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double line_width, const Eigen::Vector3f& color,
                  float opacity) {
  const double half = 0.5 * line_width;
  const double reach = half + 1.0;
  const int x0 = static_cast<int>(std::floor(std::min(from.x(), to.x()) - reach));
  const int x1 = static_cast<int>(std::ceil(std::max(from.x(), to.x()) + reach));
  const int y0 = static_cast<int>(std::floor(std::min(from.y(), to.y()) - reach));
  const int y1 = static_cast<int>(std::ceil(std::max(from.y(), to.y()) + reach));
  const Eigen::Vector2d along = to - from;
  const double length_squared = along.squaredNorm();
  for (int y = std::max(y0, 0); y <= std::min(y1, m_image.height - 1); ++y)
    for (int x = std::max(x0, 0); x <= std::min(x1, m_image.width - 1); ++x) {
      const Eigen::Vector2d centre(x + 0.5, y + 0.5);
      const double s = length_squared > 0.0 ? std::clamp((centre - from).dot(along) / length_squared, 0.0, 1.0) : 0.0;
      const double distance = (centre - (from + s * along)).norm();
      const double coverage = std::clamp(half + 0.5 - distance, 0.0, 1.0);
      if (coverage > 0.0) blend(x, y, color, static_cast<float>(coverage) * opacity);
    }
}

Eigen::Vector3f Canvas::pixel(int x, int y) const {
  const std::uint8_t* rgb = m_image.at(x, y);
  return Eigen::Vector3f(rgb[0], rgb[1], rgb[2]) / 255.0f;
}

}  // namespace myofem::render
