#include "render/color_bar_pass.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "render/color_map.hpp"

namespace myofem::render {

namespace {

const Eigen::Vector3f ink(0.08f, 0.09f, 0.11f);
const Eigen::Vector3f paper(1.0f, 1.0f, 1.0f);
constexpr float paper_opacity = 0.6f;

}  // namespace

void draw_color_bar(const ColorBar& bar, const OverlayLayout& layout, TextRasterizer& text, Canvas& canvas) {
  const PixelBox& strip = layout.color_bar;
  const int size = layout.font_px, small = layout.small_font_px;
  const std::string title = bar.units.empty() ? bar.label : bar.label + " (" + bar.units + ")";
  const int title_baseline = strip.y - std::max(2, size / 3);
  const int pad = std::max(1, size / 3);
  const int panel_top = title_baseline - text.ascent(size) - pad;
  const int panel_bottom = strip.bottom() + static_cast<int>(std::lround(1.3 * small)) + pad;
  const int panel_width = std::max(strip.width, text.width(title, size)) + 2 * pad;
  canvas.fill({strip.x - pad, panel_top, panel_width, panel_bottom - panel_top}, paper, paper_opacity);
  text.draw(canvas, strip.x, title_baseline, title, size, ink);

  for (int column = 0; column < strip.width; ++column) {
    const double t = strip.width > 1 ? static_cast<double>(column) / (strip.width - 1) : 0.0;
    canvas.fill({strip.x + column, strip.y, 1, strip.height}, map_color(bar.map, t));
  }
  canvas.outline({strip.x - 1, strip.y - 1, strip.width + 2, strip.height + 2}, ink, 0.8f);

  // the ends, and the middle of a diverging map
  const int baseline = strip.bottom() + static_cast<int>(std::lround(1.2 * small));
  const std::string low = tick_label(bar.low), high = tick_label(bar.high);
  text.draw(canvas, strip.x, baseline, low, small, ink);
  text.draw(canvas, strip.right() - text.width(high, small), baseline, high, small, ink);
  if (bar.map == ColorMapKind::coolwarm) {
    const std::string middle = tick_label(0.5 * (bar.low + bar.high));
    text.draw(canvas, strip.x + strip.width / 2 - text.width(middle, small) / 2, baseline, middle, small, ink);
  }
}

}  // namespace myofem::render
