#include "model/model_summary.hpp"

#include "model/frame_clip.hpp"

namespace myofem::model {

ModelSummary summarise(const scene::Scene& scene, const Model& model) {
  const fem::ElasticBody& body = *model.body;
  ModelSummary s;
  s.scene_file = scene.file;
  s.num_nodes = scene.mesh.num_nodes();
  s.num_unused_nodes = static_cast<int>(scene.mesh.unused_node_ids.size());
  s.num_elements = scene.mesh.num_elements();
  s.num_dofs = scene.mesh.num_dofs();
  s.num_free_dofs = body.dofs().num_free();
  s.num_fibers = model.fibers ? model.fibers->num_fibers() : 0;
  s.num_tendons = model.tendons.num_tendons();
  s.num_surfaces = static_cast<int>(scene.surfaces.size());
  for (const scene::ColliderSpec& c : scene.colliders) {
    ColliderSummary collider{c.name, c.distance->shape(), c.num_triangles, c.law.stiffness, c.law.margin, c.damping,
                             static_cast<int>(c.nodes.size()), {}};
    for (int surface : c.surfaces) collider.surfaces.push_back(scene.surfaces[surface].name);
    s.colliders.push_back(std::move(collider));
  }
  s.material = std::string(choice_name(scene.material_model));
  s.mass = body.total_mass();
  s.num_frames = frame_clip(scene).size();
  s.fps = scene.render.fps;
  s.joint = model.joint;
  return s;
}

}  // namespace myofem::model
