#pragma once
/// @file contact_sheet.hpp
/// One image of many frames of a clip, for reviewing it at a glance: the
/// frames shrunk to tiles in rows (left to right, top to bottom), each with
/// a label (its frame number and time) under it, on a dark background.

#include <string>

#include "render/canvas.hpp"
#include "render/rgb_image.hpp"
#include "render/text_rasterizer.hpp"

namespace myofem::render {

struct ContactSheetLayout {
  int columns = 0, rows = 0;
  int tile_width = 0, tile_height = 0;  ///< a frame, shrunk
  int label_height = 0;                 ///< the band under each tile
  int label_px = 0;                     ///< the label's text size
  int gap = 0;                          ///< between cells
  int margin = 0;                       ///< around the whole sheet
  int width = 0, height = 0;            ///< the sheet

  /// The tile of frame number `index` (0-based, in sheet order).
  PixelBox tile(int index) const;
  /// The label band under it.
  PixelBox label(int index) const;
};

/// The layout for `num_tiles` frames of frame_width x frame_height: tiles
/// at most tile_max_width wide (never wider than the frame), the frame's
/// aspect kept; ceil(sqrt(n)) columns, at most max_columns.
ContactSheetLayout contact_sheet_layout(int num_tiles, int frame_width, int frame_height);

inline constexpr int tile_max_width = 320;
inline constexpr int max_columns = 8;

/// `image` shrunk to width x height by area averaging (each output pixel the
/// mean of the input it covers, partial pixels weighted by their share).
RgbImage downscale(const RgbImage& image, int width, int height);

class ContactSheet {
 public:
  /// An empty sheet (the background) for `num_tiles` frames of that size.
  ContactSheet(int num_tiles, int frame_width, int frame_height);
  /// Puts a frame (frame_width x frame_height) into cell `index` with `label` under it.
  void add(int index, const RgbImage& frame, const std::string& label, TextRasterizer& text);
  const RgbImage& image() const { return m_image; }
  const ContactSheetLayout& layout() const { return m_layout; }

 private:
  ContactSheetLayout m_layout;
  RgbImage m_image;
};

}  // namespace myofem::render
