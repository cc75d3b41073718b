#pragma once
/// @file plot_pass.hpp
/// The overlay's live plot, as in the paper's figures: one quantity against
/// the clip's time in a panel at the top right, the curve solid up to the
/// frame's time and faint after it, a cursor line at the frame's time (the
/// column overlay_layout's plot_column gives) and a dot on the curve there.

#include <Eigen/Core>

#include "render/canvas.hpp"
#include "render/overlay.hpp"
#include "render/overlay_layout.hpp"
#include "render/text_rasterizer.hpp"

namespace myofem::render {

/// The cursor's colour (display RGB): a test finds its column by it.
inline const Eigen::Vector3f plot_cursor_color(0.85f, 0.12f, 0.10f);

/// Draws the plot (validated: as many values as times, low < high).
void draw_plot(const Plot& plot, const OverlayLayout& layout, TextRasterizer& text, Canvas& canvas);

}  // namespace myofem::render
