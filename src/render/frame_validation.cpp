#include "render/frame_validation.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "render/renderer.hpp"

namespace myofem::render {

namespace {

void validate_mesh(const SurfaceMesh& mesh, std::size_t index) {
  const std::string which = "mesh " + std::to_string(index) + ": ";
  if (mesh.normals.size() != mesh.positions.size()) {
    throw std::invalid_argument(which + std::to_string(mesh.normals.size()) + " normals for " +
                                std::to_string(mesh.positions.size()) + " positions");
  }
  if (!mesh.colors.empty() && mesh.colors.size() != mesh.positions.size()) {
    throw std::invalid_argument(which + std::to_string(mesh.colors.size()) + " colours for " +
                                std::to_string(mesh.positions.size()) + " positions");
  }
  if (!mesh.fiber_directions.empty() && mesh.fiber_directions.size() != mesh.positions.size()) {
    throw std::invalid_argument(which + std::to_string(mesh.fiber_directions.size()) + " fiber directions for " +
                                std::to_string(mesh.positions.size()) + " positions");
  }
  if (!(mesh.fiber_highlight >= 0.0f && mesh.fiber_highlight <= 1.0f)) {
    throw std::invalid_argument(which + "fiber_highlight must lie in [0, 1]");
  }
  if (mesh.triangles.size() % 3 != 0) {
    throw std::invalid_argument(which + "triangle index count " + std::to_string(mesh.triangles.size()) +
                                " is not a multiple of 3");
  }
  for (const std::uint32_t vertex : mesh.triangles) {
    if (vertex >= mesh.positions.size()) {
      throw std::invalid_argument(which + "triangle index " + std::to_string(vertex) + " out of range (" +
                                  std::to_string(mesh.positions.size()) + " vertices)");
    }
  }
}

}  // namespace

void validate_frame(const Frame& frame) {
  if (frame.lights.size() > static_cast<std::size_t>(Renderer::max_lights)) {
    throw std::invalid_argument("frame: " + std::to_string(frame.lights.size()) + " lights, at most " +
                                std::to_string(Renderer::max_lights));
  }
  for (const Light& light : frame.lights) {
    if (!(light.direction.norm() > 0.0)) throw std::invalid_argument("frame: a light has a zero direction");
  }
  for (std::size_t index = 0; index < frame.meshes.size(); ++index) validate_mesh(frame.meshes[index], index);
  if (!frame.arrows.empty() && !(frame.arrow_radius > 0.0f)) {
    throw std::invalid_argument("frame: arrow_radius must be positive");
  }
  if (const auto& plot = frame.overlay.plot) {
    if (plot->times.size() != plot->values.size() || plot->times.empty())
      throw std::invalid_argument("frame: the plot needs as many values as times, at least one");
    if (!(plot->high > plot->low)) throw std::invalid_argument("frame: the plot's value axis must have low < high");
  }
  if (const auto& bar = frame.overlay.color_bar) {
    if (!(bar->high > bar->low)) throw std::invalid_argument("frame: the colour bar must have low < high");
  }
}

}  // namespace myofem::render
