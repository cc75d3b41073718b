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
}

}  // namespace myofem::render
