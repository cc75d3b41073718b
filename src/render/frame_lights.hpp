#pragma once
/// @file frame_lights.hpp
/// A frame's lights as the shaders take them, and the display <-> linear
/// colour encoding the shaders use (gamma 2).
///
/// Internal to myofem::render.

#include <Eigen/Core>

#include <array>
#include <vector>

#include "render/frame.hpp"
#include "render/renderer.hpp"

namespace myofem::render {

/// The lights in the shaders' order: the key light (the first that casts
/// shadows), if any, first, then the others in the frame's order.
struct FrameLights {
  int num_lights = 0;
  int key_light = -1;  ///< 0 when the first light has the shadow map, -1 for none
  Eigen::Vector3d key_direction = Eigen::Vector3d::UnitZ();  ///< the key light's direction of travel
  std::array<float, 3 * Renderer::max_lights> toward{};    ///< unit vectors toward each light
  std::array<float, 3 * Renderer::max_lights> radiance{};  ///< linear RGB
};

/// The frame's lights (at most Renderer::max_lights, validated) in the shaders' order.
FrameLights gather_lights(const std::vector<Light>& frame_lights);

/// The inverse of shaders/surface.frag's to_display (gamma 2).
Eigen::Vector3f display_to_linear(const Eigen::Vector3f& display);
/// shaders/surface.frag's to_display.
Eigen::Vector3f linear_to_display(const Eigen::Vector3f& linear);

}  // namespace myofem::render
