#pragma once
/// @file coverage_tiles.hpp
/// Which tiles of the image a frame's triangles and lines can cover, for the
/// multisampled pass: llvmpipe pays per sample for every pixel it clears and
/// resolves, so only the tiles that geometry touches are cleared and
/// resolved (a close-up of a muscle with arrows around it leaves much of its
/// bounding rectangle empty). Conservative: each triangle marks the tiles its
/// projected bounding box, widened by a margin, overlaps.
///
/// Internal to myofem::render.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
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

class CoverageTiles {
 public:
  /// Edge of a tile, pixels.
  static constexpr int tile_size = 32;
  /// Pixels added around each projected bounding box (edge antialiasing, line width).
  static constexpr int margin = 2;

  /// @param[in] camera_matrix world -> clip space
  CoverageTiles(const Eigen::Matrix4d& camera_matrix, int width, int height);

  /// Marks the tiles of the triangles `indices[0 .. num_indices)` into
  /// `vertices` (3 position floats first, `stride` floats apart); any vertex
  /// at or behind the eye covers the whole image.
  void add_triangles(const std::vector<float>& vertices, std::size_t num_vertices, std::size_t stride,
                     const std::vector<std::uint32_t>& indices, std::size_t num_indices);
  /// Marks the tiles of segments (pairs of points, 3 floats each).
  void add_segments(const std::vector<float>& points);
  /// Marks every tile.
  void cover_everything();

  /// The covered tiles as rectangles, consecutive tiles of a row merged,
  /// clipped to the image; empty when nothing is covered.
  std::vector<PixelRect> runs() const;
  /// The bounding rectangle of runs() (empty when there are none).
  static PixelRect bounds(const std::vector<PixelRect>& runs);

 private:
  /// Marks the tiles under pixels [x0, x1] x [y0, y1] (GL convention), widened by the margin.
  void mark(double x0, double y0, double x1, double y1);
  /// The pixel of a point (GL convention); false at or behind the eye.
  bool project(const float* position, Eigen::Vector2d& pixel) const;

  Eigen::Matrix4d m_matrix;
  int m_width, m_height;
  int m_columns, m_rows;
  std::vector<std::uint8_t> m_covered;  // m_rows x m_columns
  std::vector<Eigen::Vector2d> m_projected;
  std::vector<std::uint8_t> m_valid;
};

}  // namespace myofem::render
