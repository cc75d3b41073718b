#pragma once
/// @file png_writer.hpp
/// RGB8 images to PNG with libpng: encoded in memory, then written whole or
/// not at all (util/atomic_file.hpp). The encoding is deterministic (no time
/// or text chunks): the same pixels give the same bytes.

#include <cstdint>
#include <string>
#include <vector>

#include "render/rgb_image.hpp"

namespace myofem::render {

/// Row filters PNG may apply before compression (the PNG_FILTER_* sets).
enum class PngFilter { none, sub, up, paeth, all };

/// How hard libpng/zlib work. The defaults were chosen by measurement on a
/// rendered 1280 x 720 frame (see png_writer.cpp for the numbers).
struct PngOptions {
  int compression_level = 2;           ///< zlib level 0 (store) .. 9 (smallest)
  PngFilter filter = PngFilter::none;  ///< row filter
};

/// The PNG file content of `image`. Throws std::invalid_argument when the
/// image is not valid (RgbImage::is_valid) and RenderError when libpng fails.
/// @param[in] image RGB8 pixels, top row first
/// @return the bytes of a complete PNG file (8-bit RGB, no interlace)
std::vector<std::uint8_t> encode_png(const RgbImage& image, const PngOptions& options = {});

/// Writes `image` as a PNG file at `path`, atomically: a temporary file beside
/// it is renamed over `path` once complete, and removed on failure. Throws
/// myofem::InputError naming `path` when the file cannot be written (no such
/// directory, no permission, disk full), and as encode_png does.
void write_png(const RgbImage& image, const std::string& path, const PngOptions& options = {});

}  // namespace myofem::render
