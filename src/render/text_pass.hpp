#pragma once
/// @file text_pass.hpp
/// The overlay's lines of text (the time, the activation) at the top left of
/// the image, dark on a light translucent panel so they read on any
/// background.

#include <string>
#include <vector>

#include "render/canvas.hpp"
#include "render/overlay_layout.hpp"
#include "render/text_rasterizer.hpp"

namespace myofem::render {

/// Draws `lines` (UTF-8) from the layout's first baseline down.
void draw_text_lines(const std::vector<std::string>& lines, const OverlayLayout& layout, TextRasterizer& text,
                     Canvas& canvas);

}  // namespace myofem::render
