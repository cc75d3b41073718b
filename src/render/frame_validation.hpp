#pragma once
/// @file frame_validation.hpp
/// The checks a Frame passes before anything of it is drawn.
///
/// Internal to myofem::render.

#include "render/frame.hpp"

namespace myofem::render {

/// Throws std::invalid_argument for a malformed frame: normals and positions
/// of different sizes, a triangle index out of range or a count not a
/// multiple of 3, more than Renderer::max_lights lights, a zero light
/// direction, arrows without a positive radius, per-vertex colours or fiber
/// directions not one per vertex, a plot or colour bar without a range.
void validate_frame(const Frame& frame);

}  // namespace myofem::render
