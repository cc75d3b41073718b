#pragma once
/// @file rgb_image.hpp
/// An 8-bit RGB image, the renderer's output and the PNG writer's input.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace myofem::render {

/// width x height pixels, 3 bytes each (R, G, B), rows stored top row first
/// with no padding: pixel (x, y) starts at byte 3 * (y * width + x).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  ///< 3 * width * height bytes

  /// The R, G, B bytes of pixel (x, y), y counted from the top row.
  const std::uint8_t* at(int x, int y) const { return pixels.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
  /// True when pixels holds exactly 3 * width * height bytes and both sizes are positive.
  bool is_valid() const {
    return width > 0 && height > 0 && pixels.size() == 3 * static_cast<std::size_t>(width) * height;
  }
};

}  // namespace myofem::render
