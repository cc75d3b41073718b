#pragma once
/// @file canvas.hpp
/// 2D drawing on an RgbImage, for what goes over a frame (text, plot, colour
/// bar) and for contact sheets: pixels blended with a coverage in [0, 1],
/// filled rectangles and antialiased lines. Coordinates are pixels, x right
/// and y down from the top-left corner; pixel (i, j) covers [i, i+1) x [j, j+1).
/// Deterministic: plain float arithmetic, no library state.

#include <Eigen/Core>

#include "render/rgb_image.hpp"

namespace myofem::render {

/// A rectangle of whole pixels, [x, x + width) x [y, y + height).
struct PixelBox {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
  int right() const { return x + width; }   ///< one past the last column
  int bottom() const { return y + height; }  ///< one past the last row
  bool contains(int column, int row) const { return column >= x && column < right() && row >= y && row < bottom(); }
};

class Canvas {
 public:
  /// Draws into `image` (not owned; must outlive the canvas).
  explicit Canvas(RgbImage& image) : m_image(image) {}

  int width() const { return m_image.width; }
  int height() const { return m_image.height; }

  /// pixel = (1 - a) pixel + a color with a = coverage * opacity (clamped
  /// to [0, 1]); nothing outside the image.
  /// @param[in] color display RGB in [0, 1]
  void blend(int x, int y, const Eigen::Vector3f& color, float coverage);
  /// The whole box blended with `opacity`.
  void fill(const PixelBox& box, const Eigen::Vector3f& color, float opacity = 1.0f);
  /// A one-pixel outline just inside the box.
  void outline(const PixelBox& box, const Eigen::Vector3f& color, float opacity = 1.0f);
  /// An antialiased segment of `line_width` pixels between two points
  /// (coverage from each pixel centre's distance to the segment).
  void line(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double line_width, const Eigen::Vector3f& color,
            float opacity = 1.0f);
  /// The colour of pixel (x, y), display RGB in [0, 1].
  Eigen::Vector3f pixel(int x, int y) const;

 private:
  RgbImage& m_image;
};

}  // namespace myofem::render
