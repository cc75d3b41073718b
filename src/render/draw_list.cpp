#include "render/draw_list.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <utility>

namespace myofem::render {

void DrawList::clear() {
  vertex_data.clear();
  index_data.clear();
  draws.clear();
  num_caster_vertices = 0;
  num_caster_indices = 0;
}

void DrawList::append_mesh(const SurfaceMesh& mesh) {
  const auto base = static_cast<std::uint32_t>(vertex_data.size() / floats_per_vertex);
  const bool per_vertex_color = !mesh.colors.empty();
  const bool fibers = !mesh.fiber_directions.empty() && mesh.fiber_highlight > 0.0f;
  for (std::size_t vertex = 0; vertex < mesh.positions.size(); ++vertex) {
    const Eigen::Vector3f& position = mesh.positions[vertex];
    const Eigen::Vector3f& normal = mesh.normals[vertex];
    const Eigen::Vector3f& color = per_vertex_color ? mesh.colors[vertex] : mesh.color;
    Eigen::Vector3f fiber = Eigen::Vector3f::Zero();
    if (fibers) {
      const float length = mesh.fiber_directions[vertex].norm();
      if (length > 0.0f) fiber = (mesh.fiber_highlight / length) * mesh.fiber_directions[vertex];
    }
    vertex_data.insert(vertex_data.end(), {position.x(), position.y(), position.z(), normal.x(), normal.y(),
                                           normal.z(), color.x(), color.y(), color.z(), fiber.x(), fiber.y(), fiber.z()});
  }
  DrawItem item;
  item.first_index = index_data.size();
  item.num_indices = mesh.triangles.size();
  item.specular = mesh.specular;
  // wind every triangle counter-clockwise seen from the side its vertex
  // normals point to, so back faces can be culled (llvmpipe's multisampled
  // path shades hidden fragments too: culling halves a closed surface's cost)
  for (std::size_t corner = 0; corner < mesh.triangles.size(); corner += 3) {
    const std::uint32_t a = mesh.triangles[corner];
    std::uint32_t b = mesh.triangles[corner + 1];
    std::uint32_t c = mesh.triangles[corner + 2];
    const Eigen::Vector3f face_normal =
        (mesh.positions[b] - mesh.positions[a]).cross(mesh.positions[c] - mesh.positions[a]);
    if (face_normal.dot(mesh.normals[a] + mesh.normals[b] + mesh.normals[c]) < 0.0f) std::swap(b, c);
    index_data.insert(index_data.end(), {base + a, base + b, base + c});
  }
  if (item.num_indices > 0) draws.push_back(item);
}

void DrawList::append_plain_vertex(const Eigen::Vector3f& position, const Eigen::Vector3f& normal) {
  vertex_data.insert(vertex_data.end(), {position.x(), position.y(), position.z(), normal.x(), normal.y(), normal.z(),
                                         0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f});
}

void DrawList::end_casters() {
  num_caster_vertices = vertex_data.size() / floats_per_vertex;
  num_caster_indices = index_data.size();
}

SceneBounds caster_bounds(const DrawList& list, const Camera& camera) {
  Eigen::AlignedBox3d box;
  for (std::size_t offset = 0; offset < list.num_caster_vertices * floats_per_vertex; offset += floats_per_vertex) {
    box.extend(Eigen::Vector3d(list.vertex_data[offset], list.vertex_data[offset + 1], list.vertex_data[offset + 2]));
  }
  SceneBounds bounds;
  bounds.has_casters = list.num_caster_indices > 0 && !box.isEmpty();
  if (bounds.has_casters) {
    bounds.centre = box.center();
    bounds.radius = std::max(0.5 * box.diagonal().norm(), 1e-3);
  } else {
    bounds.centre = camera.target;
    bounds.radius = std::max(0.25 * (camera.eye - camera.target).norm(), 1e-3);
  }
  return bounds;
}

}  // namespace myofem::render
