#pragma once
/// @file pixel_bounds.hpp
/// The rectangle of pixels that a set of world points can cover, for the
/// scissor of the multisampled pass (llvmpipe pays per sample for every
/// rasterised fragment, so only that rectangle is drawn multisampled).
///
/// Internal to myofem::render.

#include <Eigen/Core>

#include <cstddef>
#include <limits>
#include <vector>

namespace myofem::render {

/// A rectangle of pixels in GL's convention (origin bottom left), for glScissor.
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  bool is_empty() const { return width <= 0 || height <= 0; }
};

/// The pixels that the points added (3 floats each, `stride` floats apart)
/// can cover, with a margin; the whole image when a point is at or behind the eye.
class PixelBounds {
 public:
  /// @param[in] camera_matrix world -> clip space
  PixelBounds(const Eigen::Matrix4d& camera_matrix, int width, int height)
      : m_matrix(camera_matrix), m_width(width), m_height(height) {}

  /// Adds the first num_points points of `points`, `stride` floats apart.
  void add(const std::vector<float>& points, std::size_t num_points, std::size_t stride);
  /// Makes rect() the whole image.
  void cover_everything() { m_whole = true; }
  /// The bounding rectangle of the points added, widened by scissor_margin
  /// pixels and clamped to the image; empty when nothing was added.
  PixelRect rect() const;

  /// Pixels added around the projected bounds (edge antialiasing, line width).
  static constexpr int scissor_margin = 2;

 private:
  Eigen::Matrix4d m_matrix;
  int m_width;
  int m_height;
  bool m_whole = false;
  Eigen::Vector2d m_low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d m_high = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
};

}  // namespace myofem::render
