#pragma once
/// @file overlay_layout.hpp
/// Where the overlay goes in an image of a given size, as a pure function of
/// that size (so a test can find the plot's cursor column): the text lines at
/// the top left, the plot's panel at the top right, the colour bar at the
/// bottom left. Sizes scale with the image's height (720 pixels: 18-pixel text).

#include <string>

#include "render/canvas.hpp"

namespace myofem::render {

struct OverlayLayout {
  int font_px = 0;        ///< pixel size of the text lines and titles
  int small_font_px = 0;  ///< pixel size of tick labels
  int margin = 0;         ///< pixels from the image's edges
  int text_x = 0;         ///< left edge of the text lines
  int first_baseline = 0; ///< row of the first text line's baseline
  int line_step = 0;      ///< rows from one baseline to the next
  PixelBox plot_panel;    ///< the plot's background
  PixelBox plot_area;     ///< inside the axes: time runs across its columns, the value up its rows
  PixelBox color_bar;     ///< the colour bar's gradient
};

/// The layout for an image of width x height pixels (both >= 2).
OverlayLayout overlay_layout(int width, int height);

/// The column of time t in the plot area: t0 at its first column, t1 at its
/// last, linear between (rounded), clamped to the area.
int plot_column(const PixelBox& area, double t0, double t1, double t);
/// The row of a value: `low` on the area's last row, `high` on its first, clamped.
double plot_row(const PixelBox& area, double low, double high, double value);

/// A number in at most 7 characters for tick labels: "%.4g" between 0.01 and
/// 1e4 ("2648", "0.8918"), else a mantissa of three digits and a bare
/// exponent ("2.77e5", "-1.5e-3"); 0 as "0".
std::string tick_label(double value);

}  // namespace myofem::render
