#pragma once
// Reads PNG files back with libpng's simplified API (independent of our writer).

#include <png.h>

#include <string>

#include "render/rgb_image.hpp"

namespace myofem::testing {

/// An 8-bit RGB image; invalid (empty) when the file cannot be read.
inline render::RgbImage read_png_image(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  render::RgbImage out;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return out;
  image.format = PNG_FORMAT_RGB;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.pixels.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.pixels.data(), 0, nullptr)) return {};
  return out;
}

}  // namespace myofem::testing
