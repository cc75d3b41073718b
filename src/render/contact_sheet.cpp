#include "render/contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace myofem::render {

namespace {

const Eigen::Vector3f sheet_background(0.13f, 0.14f, 0.16f);
const Eigen::Vector3f label_ink(0.88f, 0.89f, 0.91f);

}  // namespace

PixelBox ContactSheetLayout::tile(int index) const {
  const int column = index % columns, row = index / columns;
  return {margin + column * (tile_width + gap), margin + row * (tile_height + label_height + gap), tile_width,
          tile_height};
}

PixelBox ContactSheetLayout::label(int index) const {
  const PixelBox above = tile(index);
  return {above.x, above.bottom(), tile_width, label_height};
}

ContactSheetLayout contact_sheet_layout(int num_tiles, int frame_width, int frame_height) {
  if (num_tiles < 1 || frame_width < 1 || frame_height < 1)
    throw std::invalid_argument("contact sheet: needs at least one frame of a positive size");
  ContactSheetLayout layout;
  layout.columns = std::min({max_columns, num_tiles, static_cast<int>(std::ceil(std::sqrt(num_tiles)))});
  layout.rows = (num_tiles + layout.columns - 1) / layout.columns;
  layout.tile_width = std::min(frame_width, tile_max_width);
  layout.tile_height = std::max(1, static_cast<int>(std::lround(static_cast<double>(frame_height) * layout.tile_width /
                                                                frame_width)));
  layout.label_px = std::max(8, layout.tile_width / 22);
  layout.label_height = static_cast<int>(std::lround(1.7 * layout.label_px));
  layout.gap = std::max(2, layout.tile_width / 64);
  layout.margin = 2 * layout.gap;
  layout.width = 2 * layout.margin + layout.columns * layout.tile_width + (layout.columns - 1) * layout.gap;
  layout.height = 2 * layout.margin + layout.rows * (layout.tile_height + layout.label_height) + (layout.rows - 1) * layout.gap;
  return layout;
}

RgbImage downscale(const RgbImage& image, int width, int height) {
  RgbImage out;
  out.width = width;
  out.height = height;
  out.pixels.assign(3 * static_cast<std::size_t>(width) * height, 0);
  const double sx = static_cast<double>(image.width) / width, sy = static_cast<double>(image.height) / height;
  for (int y = 0; y < height; ++y) {
    const double y0 = y * sy, y1 = (y + 1) * sy;
    for (int x = 0; x < width; ++x) {
      const double x0 = x * sx, x1 = (x + 1) * sx;
      double sum[3] = {0.0, 0.0, 0.0}, total = 0.0;
      for (int j = static_cast<int>(std::floor(y0)); j < std::min(image.height, static_cast<int>(std::ceil(y1))); ++j) {
        const double wy = std::min(y1, j + 1.0) - std::max(y0, static_cast<double>(j));
        for (int i = static_cast<int>(std::floor(x0)); i < std::min(image.width, static_cast<int>(std::ceil(x1))); ++i) {
          const double w = wy * (std::min(x1, i + 1.0) - std::max(x0, static_cast<double>(i)));
          const std::uint8_t* rgb = image.at(i, j);
          for (int c = 0; c < 3; ++c) sum[c] += w * rgb[c];
          total += w;
        }
      }
      std::uint8_t* target = out.pixels.data() + 3 * (static_cast<std::size_t>(y) * width + x);
      for (int c = 0; c < 3; ++c) target[c] = static_cast<std::uint8_t>(std::lround(sum[c] / total));
    }
  }
  return out;
}

ContactSheet::ContactSheet(int num_tiles, int frame_width, int frame_height)
    : m_layout(contact_sheet_layout(num_tiles, frame_width, frame_height)) {
  m_image.width = m_layout.width;
  m_image.height = m_layout.height;
  m_image.pixels.resize(3 * static_cast<std::size_t>(m_image.width) * m_image.height);
  Canvas canvas(m_image);
  canvas.fill({0, 0, m_image.width, m_image.height}, sheet_background);
}

void ContactSheet::add(int index, const RgbImage& frame, const std::string& label, TextRasterizer& text) {
  const PixelBox cell = m_layout.tile(index);
  const RgbImage tile = downscale(frame, cell.width, cell.height);
  for (int y = 0; y < cell.height; ++y)
    std::copy_n(tile.at(0, y), 3 * static_cast<std::size_t>(cell.width),
                m_image.pixels.data() + 3 * (static_cast<std::size_t>(cell.y + y) * m_image.width + cell.x));
  const PixelBox band = m_layout.label(index);
  Canvas canvas(m_image);
  const int size = m_layout.label_px;
  const int x = band.x + (band.width - text.width(label, size)) / 2;
  const int baseline = band.y + (band.height + text.ascent(size) - text.descent(size)) / 2;
  text.draw(canvas, x, baseline, label, size, label_ink);
}

}  // namespace myofem::render
