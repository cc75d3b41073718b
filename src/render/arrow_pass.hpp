#pragma once
/// @file arrow_pass.hpp
/// The paper's force arrows: one mesh of shafts and heads (arrow_mesh.hpp),
/// with as many facets as the nearest arrow's size on screen needs, appended
/// to the shadow casters and drawn with the surfaces.
///
/// Internal to myofem::render.

#include "render/draw_list.hpp"
#include "render/frame.hpp"

namespace myofem::render {

/// Appends the frame's arrows (if any) to `list` as one surface draw call.
/// @param[in] image_height pixels, for the facet count
void append_arrows(const Frame& frame, int image_height, DrawList& list);

}  // namespace myofem::render
