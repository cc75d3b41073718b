#pragma once
/// @file model_summary.hpp
/// What `myofem info` tells of a scene and the model built from it: sizes,
/// the material, the mass, the clip `render` draws (so a farm can split it
/// without simulating), the colliders and the [joint].

#include <optional>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "scene/scene.hpp"

namespace myofem::model {

struct ColliderSummary {
  std::string name;
  std::string shape;           ///< "plane", "sphere", ..., "mesh"
  int num_triangles = 0;       ///< a mesh's (0 for analytic shapes)
  double stiffness = 0.0;      ///< dyne/cm per cm
  double margin = 0.0;         ///< cm
  double damping = 0.0;        ///< dyne s/cm
  int num_nodes = 0;           ///< nodes that collide
  std::vector<std::string> surfaces;  ///< names of the [[surface]]s whose vertices collide
};

struct ModelSummary {
  std::string scene_file;
  int num_nodes = 0;
  int num_unused_nodes = 0;  ///< dropped from the mesh: no brick uses them
  int num_elements = 0;
  int num_dofs = 0;
  int num_free_dofs = 0;
  int num_fibers = 0;
  int num_tendons = 0;
  int num_surfaces = 0;
  std::vector<ColliderSummary> colliders;
  std::string material;  ///< [material] model
  double mass = 0.0;     ///< g
  long num_frames = 0;   ///< of the clip `render` draws
  double fps = 0.0;
  std::optional<JointModel> joint;
};

/// @param[in] model built from `scene` (ModelParts::summary is enough)
ModelSummary summarise(const scene::Scene& scene, const Model& model);

}  // namespace myofem::model
