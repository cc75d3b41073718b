#pragma once
/// @file color_bar_pass.hpp
/// The key of the field on the surfaces: the colour map as a strip at the
/// bottom left, its label and units above, the values at its ends (and its
/// middle) below.

#include "render/canvas.hpp"
#include "render/overlay.hpp"
#include "render/overlay_layout.hpp"
#include "render/text_rasterizer.hpp"

namespace myofem::render {

/// Draws the colour bar (validated: low < high).
void draw_color_bar(const ColorBar& bar, const OverlayLayout& layout, TextRasterizer& text, Canvas& canvas);

}  // namespace myofem::render
