#include "render/plot_pass.hpp"

#include <algorithm>
#include <cmath>

namespace myofem::render {

namespace {

const Eigen::Vector3f ink(0.08f, 0.09f, 0.11f);
const Eigen::Vector3f grid(0.55f, 0.57f, 0.60f);
const Eigen::Vector3f curve(0.10f, 0.25f, 0.55f);
const Eigen::Vector3f paper(1.0f, 1.0f, 1.0f);
constexpr float paper_opacity = 0.72f;

}  // namespace

void draw_plot(const Plot& plot, const OverlayLayout& layout, TextRasterizer& text, Canvas& canvas) {
  const PixelBox& panel = layout.plot_panel;
  const PixelBox& area = layout.plot_area;
  const double t0 = plot.times.front(), t1 = plot.times.back();
  const double scale = layout.font_px / 18.0;
  const double line_width = std::max(1.0, 2.0 * scale);
  canvas.fill(panel, paper, paper_opacity);
  canvas.outline(panel, grid);

  // title, axes and their end ticks
  const std::string title = plot.units.empty() ? plot.label : plot.label + " (" + plot.units + ")";
  // the title from the panel's left, so that it fits at small sizes
  text.draw(canvas, panel.x + layout.small_font_px / 2, panel.y + static_cast<int>(std::lround(1.35 * layout.font_px)), title,
            layout.font_px, ink);
  canvas.fill({area.x - 1, area.y, 1, area.height}, ink);
  canvas.fill({area.x - 1, area.bottom(), area.width + 1, 1}, ink);
  const int small = layout.small_font_px;
  for (const double value : {plot.low, plot.high}) {
    const std::string label = tick_label(value);
    const int row = static_cast<int>(plot_row(area, plot.low, plot.high, value));
    canvas.fill({area.x - 1 - small / 3, row, small / 3, 1}, ink);
    text.draw(canvas, area.x - small / 2 - text.width(label, small), row + small / 3, label, small, ink);
  }
  if (plot.low < 0.0 && plot.high > 0.0) {
    const int zero = static_cast<int>(plot_row(area, plot.low, plot.high, 0.0));
    canvas.fill({area.x, zero, area.width, 1}, grid, 0.6f);
  }
  const int time_baseline = area.bottom() + static_cast<int>(std::lround(1.25 * small));
  const std::string first = tick_label(t0) + " s", last = tick_label(t1) + " s";
  text.draw(canvas, area.x, time_baseline, first, small, ink);
  text.draw(canvas, area.right() - text.width(last, small), time_baseline, last, small, ink);

  // the curve: faint over the whole clip, solid up to the cursor
  auto point = [&](double t, double value) {
    return Eigen::Vector2d(plot_column(area, t0, t1, t) + 0.5, plot_row(area, plot.low, plot.high, value));
  };
  for (std::size_t i = 1; i < plot.times.size(); ++i) {
    const Eigen::Vector2d a = point(plot.times[i - 1], plot.values[i - 1]);
    const Eigen::Vector2d b = point(plot.times[i], plot.values[i]);
    const bool past = plot.times[i] <= plot.cursor_time;
    canvas.line(a, b, line_width, curve, past ? 1.0f : 0.3f);
    if (!past && plot.times[i - 1] < plot.cursor_time) {  // the segment the cursor cuts: solid up to it
      const double s = (plot.cursor_time - plot.times[i - 1]) / (plot.times[i] - plot.times[i - 1]);
      canvas.line(a, a + s * (b - a), line_width, curve);
    }
  }

  // the cursor, and a dot where it meets the curve
  const int column = plot_column(area, t0, t1, plot.cursor_time);
  canvas.fill({column, area.y, std::max(1, static_cast<int>(std::lround(scale))), area.height}, plot_cursor_color);
  const auto upper = std::upper_bound(plot.times.begin(), plot.times.end(), plot.cursor_time);
  const std::size_t i = std::clamp<std::size_t>(static_cast<std::size_t>(upper - plot.times.begin()), 1, plot.times.size() - 1);
  double value = plot.values.back();
  if (plot.times.size() > 1) {
    const double span = plot.times[i] - plot.times[i - 1];
    const double s = span > 0.0 ? std::clamp((plot.cursor_time - plot.times[i - 1]) / span, 0.0, 1.0) : 1.0;
    value = plot.values[i - 1] + s * (plot.values[i] - plot.values[i - 1]);
  }
  const Eigen::Vector2d dot(column + 0.5, plot_row(area, plot.low, plot.high, value));
  canvas.line(dot, dot, 2.5 * line_width, plot_cursor_color);
}

}  // namespace myofem::render
