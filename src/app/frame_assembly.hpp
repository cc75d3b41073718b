#pragma once
/// @file frame_assembly.hpp
/// Turns a scene and a simulated state into what the renderer draws: the
/// embedded surfaces deformed by the FEM mesh (normals recomputed), the
/// props, the paper's force arrows at the nodes, the mesh's outer faces when
/// no surface shows the muscle, and an optional FEM wireframe, seen from the
/// scene's camera (what it leaves out framed from the rest geometry).
/// Only `render` builds one: no other command loads or embeds surfaces.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

#include "app/camera_framing.hpp"
#include "embed/fiber_tangents.hpp"
#include "embed/surface_embedding.hpp"
#include "embed/surface_mesh.hpp"
#include "model/trajectory_sample.hpp"
#include "render/frame.hpp"
#include "scene/scene.hpp"

namespace myofem::app {

/// What a frame shows beyond the state: where it is seen from, the field's
/// colours on the surfaces, the overlay.
struct FrameLook {
  View view;  ///< eye, target, up, fov and ground, scene coordinates
  /// Per [[surface]] (scene order): display colours per vertex; an empty
  /// entry (or none) keeps the surface's own colour.
  std::vector<std::vector<Eigen::Vector3f>> surface_colors;
  std::vector<Eigen::Vector3f> mesh_surface_colors;  ///< the mesh's outer faces' (when drawn)
  render::Overlay overlay;
};

class FrameAssembly {
 public:
  /// Loads every [[surface]] and embeds the embedded ones in the rest mesh
  /// (once). Keeps a reference to the scene (it must outlive it). Needs no
  /// model: a frame is drawn from a sample alone (simulated or cached).
  explicit FrameAssembly(const scene::Scene& scene);

  /// The frame at one sample: nodes at X + displacement, arrows from its
  /// forces, seen from view() (the rest geometry's framing).
  render::Frame frame(const model::TrajectorySample& sample) const;
  /// The same with the look's camera, ground, colours and overlay.
  render::Frame frame(const model::TrajectorySample& sample, const FrameLook& look) const;

  /// Surface `index`'s vertices (scene order, scene coordinates, cm) with the
  /// mesh's nodes at `nodes` (#nodes x 3): deformed when embedded, moved by
  /// `joint` (the [joint]'s rigid transform, joint_transform()) when it rides
  /// on the joint's body, else at rest.
  embed::SurfaceVertices surface_vertices(std::size_t index, const embed::SurfaceVertices& nodes,
                                          const Eigen::Isometry3d& joint = Eigen::Isometry3d::Identity()) const;
  /// The [joint]'s body transform at a sample (identity without a joint): a
  /// dynamic joint's angle is the sample's, a kinematic one's follows the
  /// muscle's end by inverse kinematics.
  Eigen::Isometry3d joint_transform(const model::TrajectorySample& sample) const;
  /// Surface `index` as loaded (rest vertices, triangles).
  const embed::TriangleMesh& surface_mesh(std::size_t index) const { return m_surfaces[index].mesh; }
  std::size_t num_surfaces() const { return m_surfaces.size(); }
  /// Whether surface `index` rides on the mesh (the muscle), and its embedding.
  bool is_embedded(std::size_t index) const { return m_surfaces.at(index).embedded; }
  const embed::SurfaceEmbedding& embedding(std::size_t index) const { return m_surfaces.at(index).embedding; }
  /// The nodes on the mesh's outer faces, in the order of mesh_surface_vertices (empty: not drawn).
  const std::vector<int>& mesh_surface_nodes() const { return m_skin_nodes; }

  /// The muscle's points with the mesh's nodes at `nodes`: every embedded
  /// surface's vertices, and the mesh's outer faces' nodes when they are
  /// drawn (scene coordinates, cm).
  embed::SurfaceVertices muscle_points(const embed::SurfaceVertices& nodes) const;
  /// The props' vertices (the surfaces that do not ride on the mesh), those
  /// on the joint's body moved by `joint`; with `triangles`, also theirs (into the rows returned).
  embed::SurfaceVertices context_points(const Eigen::Isometry3d& joint = Eigen::Isometry3d::Identity(),
                                        embed::SurfaceTriangles* triangles = nullptr) const;
  /// Every rest node and surface vertex (what the rest view frames).
  const embed::SurfaceVertices& rest_points() const { return m_rest_points; }
  /// The nodes' current positions (#nodes x 3, cm) at a sample.
  embed::SurfaceVertices node_positions(const model::TrajectorySample& sample) const;

  /// The scene's world (up = camera up) to the renderer's (up = +z).
  const Eigen::Matrix3d& to_render() const { return m_to_render; }
  /// The camera and ground, in scene coordinates.
  const View& view() const { return m_view; }
  /// Whether the mesh's outer faces are drawn (the last of the frame's meshes).
  bool draws_mesh_surface() const { return !m_skin_nodes.empty(); }
  /// The outer faces' vertices (the nodes on them) with the mesh's nodes at
  /// `nodes`, and their triangles: what is drawn, for export.
  embed::SurfaceVertices mesh_surface_vertices(const embed::SurfaceVertices& nodes) const;
  const embed::SurfaceTriangles& mesh_surface_triangles() const { return m_skin_triangles; }

 private:
  struct Surface {
    std::size_t spec_index;  // into scene.surfaces
    embed::TriangleMesh mesh;
    embed::SurfaceEmbedding embedding;  // empty for props
    bool embedded;
    bool on_joint;  // a prop moved by the joint's transform
    int first_node = 0, num_nodes = 0;  // embedded: its muscle's nodes in the scene's mesh
    std::vector<std::uint32_t> triangles;
    render::SurfaceMesh rest;  // props: drawn as they are
    embed::FiberTangents fibers;  // embedded surfaces over fibers, with a fiber highlight
  };
  render::SurfaceMesh draw(const Surface& surface, const embed::SurfaceVertices& vertices) const;

  render::SurfaceMesh draw_mesh_surface(const embed::SurfaceVertices& nodes) const;
  /// The fibers' direction at the vertices of `tangents`, in the renderer's frame.
  std::vector<Eigen::Vector3f> fiber_directions(const embed::FiberTangents& tangents,
                                                const embed::SurfaceVertices& nodes) const;
  /// Vertices (scene coordinates) with their normals, in the renderer's frame.
  render::SurfaceMesh shaded(const embed::SurfaceVertices& vertices, const embed::SurfaceTriangles& triangles,
                             const std::vector<std::uint32_t>& indices, const Eigen::Vector3d& color,
                             double specular) const;

  const scene::Scene& m_scene;
  Eigen::VectorXd m_reference;  // full 3n rest positions, cm
  Eigen::Matrix3d m_to_render;
  std::vector<Surface> m_surfaces;
  View m_view;
  std::vector<int> m_skin_nodes;                // the nodes on outer faces (empty: none drawn)
  embed::SurfaceTriangles m_skin_triangles;     // into m_skin_nodes
  std::vector<std::uint32_t> m_skin_indices;    // the same, as drawn
  embed::FiberTangents m_skin_fibers;           // at the skin's nodes, with a fiber highlight
  embed::SurfaceVertices m_rest_points;
};

}  // namespace myofem::app
