#pragma once
/// @file draw_list.hpp
/// The CPU side of one frame's triangles, in the layout the renderer's GL
/// buffers take: interleaved vertices, indices, and the draw calls of the
/// colour pass. The shadow casters (meshes and arrows) come first in both
/// arrays, so the shadow pass draws them with one call; the ground's
/// rectangles follow.
///
/// Internal to myofem::render.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/frame.hpp"

namespace myofem::render {

/// Floats per interleaved vertex: position (3 floats, cm), normal (3),
/// display colour (3), fiber direction scaled by the highlight's weight (3;
/// zero: no fiber highlight).
inline constexpr int floats_per_vertex = 12;
/// Offsets of the attributes in a vertex, floats.
inline constexpr int normal_offset = 3;
inline constexpr int color_offset = 6;
inline constexpr int fiber_offset = 9;

/// What one glDrawElements call of the colour pass draws.
enum class DrawKind {
  surface,          ///< a mesh or the arrows: surface.frag
  shadowed_ground,  ///< ground the key light's shadow may reach: ground.frag with shadow taps
  open_ground,      ///< ground no shadow reaches: ground.frag without taps
};

/// One draw call: a run of indices and how to shade it.
struct DrawItem {
  std::size_t first_index = 0;
  std::size_t num_indices = 0;
  float specular = 0.0f;
  DrawKind kind = DrawKind::surface;
};

/// The shadow casters' bounding sphere, or a stand-in around the camera target.
struct SceneBounds {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 1.0;
  bool has_casters = false;
};

/// A frame's geometry, re-filled every frame into storage that only grows.
struct DrawList {
  std::vector<float> vertex_data;           ///< floats_per_vertex per vertex
  std::vector<std::uint32_t> index_data;    ///< 3 per triangle
  std::vector<DrawItem> draws;
  std::size_t num_caster_vertices = 0;      ///< the casters come first in vertex_data ...
  std::size_t num_caster_indices = 0;       ///< ... and in index_data

  /// Empties the arrays and the draw calls (keeping their storage).
  void clear();
  /// Appends a mesh as one surface draw call, each triangle wound
  /// counter-clockwise seen from the side its vertex normals point to (so
  /// back faces can be culled). The mesh has been validated.
  void append_mesh(const SurfaceMesh& mesh);
  /// Appends one vertex with no colour and no fiber direction (the ground's).
  void append_plain_vertex(const Eigen::Vector3f& position, const Eigen::Vector3f& normal);
  /// Marks everything appended so far as the shadow casters.
  void end_casters();
};

/// The bounding sphere of the casters (the box's centre and half diagonal),
/// or, without casters, a sphere around the camera's target.
SceneBounds caster_bounds(const DrawList& list, const Camera& camera);

}  // namespace myofem::render
