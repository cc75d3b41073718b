#include "render/overlay_layout.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace myofem::render {

namespace {

int scaled(double pixels_at_720, double scale, int at_least) {
  return std::max(at_least, static_cast<int>(std::lround(pixels_at_720 * scale)));
}

}  // namespace

OverlayLayout overlay_layout(int width, int height) {
  const double scale = height / 720.0;
  OverlayLayout layout;
  layout.font_px = scaled(18.0, scale, 8);
  layout.small_font_px = scaled(14.0, scale, 7);
  layout.margin = scaled(14.0, scale, 2);
  layout.text_x = 2 * layout.margin;
  layout.first_baseline = layout.margin + static_cast<int>(std::lround(1.45 * layout.font_px));
  layout.line_step = static_cast<int>(std::lround(1.3 * layout.font_px));

  PixelBox& panel = layout.plot_panel;
  panel.width = static_cast<int>(std::lround(0.30 * width));
  panel.height = static_cast<int>(std::lround(0.24 * height));
  panel.x = width - layout.margin - panel.width;
  panel.y = layout.margin;
  PixelBox& area = layout.plot_area;
  area.x = panel.x + static_cast<int>(std::lround(4.6 * layout.small_font_px));
  area.y = panel.y + static_cast<int>(std::lround(1.9 * layout.font_px));
  area.width = std::max(2, panel.right() - static_cast<int>(std::lround(1.2 * layout.small_font_px)) - area.x);
  area.height = std::max(2, panel.bottom() - static_cast<int>(std::lround(1.7 * layout.small_font_px)) - area.y);

  PixelBox& bar = layout.color_bar;
  bar.width = static_cast<int>(std::lround(0.26 * width));
  bar.height = scaled(14.0, scale, 3);
  bar.x = 2 * layout.margin;
  bar.y = height - layout.margin - static_cast<int>(std::lround(1.6 * layout.small_font_px)) - bar.height;
  return layout;
}

int plot_column(const PixelBox& area, double t0, double t1, double t) {
  const double fraction = t1 > t0 ? std::clamp((t - t0) / (t1 - t0), 0.0, 1.0) : 0.0;
  return area.x + static_cast<int>(std::lround(fraction * (area.width - 1)));
}

double plot_row(const PixelBox& area, double low, double high, double value) {
  const double fraction = std::clamp((value - low) / (high - low), 0.0, 1.0);
  return area.y + (1.0 - fraction) * (area.height - 1) + 0.5;
}

std::string tick_label(double value) {
  char text[32];
  const double magnitude = std::abs(value);
  if (value == 0.0 || (magnitude >= 0.01 && magnitude < 1e4)) {
    std::snprintf(text, sizeof text, "%.4g", value);
    return text;
  }
  int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
  double mantissa = value / std::pow(10.0, exponent);
  if (std::abs(std::round(mantissa * 100.0) / 100.0) >= 10.0) {
    mantissa /= 10.0;
    ++exponent;
  }
  std::snprintf(text, sizeof text, "%.3ge%d", mantissa, exponent);
  return text;
}

}  // namespace myofem::render
