#pragma once
/// @file frame_assembly.hpp
/// Turns a scene and a simulated state into what the renderer draws: the
/// embedded surfaces deformed by the FEM mesh (normals recomputed), the
/// props, the paper's force arrows at the nodes and an optional FEM wireframe.
/// Only `render` builds one: no other command loads or embeds surfaces.

#include <Eigen/Core>

#include <vector>

#include "embed/surface_embedding.hpp"
#include "embed/surface_mesh.hpp"
#include "render/frame.hpp"
#include "scene/dynamics.hpp"
#include "scene/model.hpp"
#include "scene/scene.hpp"

namespace myofem::app {

class FrameAssembly {
 public:
  /// Loads every [[surface]] and embeds the embedded ones in the rest mesh
  /// (once). Keeps references to scene and model (they must outlive it).
  FrameAssembly(const scene::Scene& scene, const scene::Model& model);

  /// The frame at one state of dynamics() (displacement and velocity).
  /// Props on the [joint]'s body are drawn with its rigid transform there.
  render::Frame frame(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity) const;

  /// The scene's world (up = camera up) to the renderer's (up = +z).
  const Eigen::Matrix3d& to_render() const { return m_to_render; }

  /// The equations whose states frame() draws.
  const scene::Dynamics& dynamics() const { return m_dynamics; }

 private:
  struct Surface {
    std::size_t spec_index;  // into scene.surfaces
    embed::TriangleMesh mesh;
    embed::SurfaceEmbedding embedding;  // empty for props
    bool embedded;
    bool on_joint;  // a prop moved by the joint's transform
    std::vector<std::uint32_t> triangles;
    render::SurfaceMesh rest;  // props: drawn as they are
  };
  render::SurfaceMesh draw(const Surface& surface, const embed::SurfaceVertices& vertices) const;

  const scene::Scene& m_scene;
  const scene::Model& m_model;
  scene::Dynamics m_dynamics;
  Eigen::Matrix3d m_to_render;
  std::vector<Surface> m_surfaces;
};

}  // namespace myofem::app
