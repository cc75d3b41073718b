#include "scene/muscle_scene.hpp"

#include <stdexcept>

namespace myofem::scene {

namespace {

/// Node indices of Scene::mesh to the muscle's own.
std::vector<int> own_nodes(const std::vector<int>& nodes, int first_node) {
  std::vector<int> out(nodes);
  for (int& node : out) node -= first_node;
  return out;
}

}  // namespace

Scene muscle_scene(const Scene& scene, int muscle) {
  if (muscle < 0 || muscle >= static_cast<int>(scene.muscles.size()))
    throw std::out_of_range("muscle_scene: no muscle " + std::to_string(muscle));
  const MuscleEntry& entry = scene.muscles[muscle];
  const int first = entry.first_node;
  Scene out;
  out.file = scene.file;
  out.mesh = entry.mesh;
  out.material_model = entry.material_model;
  out.material = entry.material;
  out.gravity = scene.gravity;
  out.damping = scene.damping;
  out.simulation = scene.simulation;
  out.muscle = entry.fibers;
  out.quick_release = scene.quick_release;
  out.camera = scene.camera;
  out.lights = scene.lights;
  out.render = scene.render;
  for (FixedSet set : scene.fixed)
    if (set.muscle == muscle) {
      set.nodes = own_nodes(set.nodes, first);
      set.muscle = 0;
      out.fixed.push_back(std::move(set));
    }
  for (NodalLoad load : scene.nodal_loads)
    if (load.muscle == muscle) {
      load.nodes = own_nodes(load.nodes, first);
      load.muscle = 0;
      out.nodal_loads.push_back(std::move(load));
    }
  for (TendonSpec tendon : scene.tendons)
    if (tendon.muscle == muscle) {
      tendon.nodes = own_nodes(tendon.nodes, first);
      tendon.muscle = 0;
      if (tendon.measure) out.measured_tendon = static_cast<int>(out.tendons.size());
      out.tendons.push_back(std::move(tendon));
    }
  if (out.measured_tendon < 0 && !out.tendons.empty()) out.measured_tendon = static_cast<int>(out.tendons.size()) - 1;
  // its embedded surfaces, and where each went (the colliders name them by index)
  std::vector<int> surface_index(scene.surfaces.size(), -1);
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i)
    if (scene.surfaces[i].embedded && scene.surfaces[i].muscle == muscle) {
      surface_index[i] = static_cast<int>(out.surfaces.size());
      SurfaceSpec surface = scene.surfaces[i];
      surface.muscle = 0;
      out.surfaces.push_back(std::move(surface));
    }
  for (ColliderSpec collider : scene.colliders)
    if (collider.muscle == muscle) {
      collider.nodes = own_nodes(collider.nodes, first);
      for (int& index : collider.surfaces) index = surface_index[index];
      collider.muscle = 0;
      out.colliders.push_back(std::move(collider));
    }
  return out;
}

}  // namespace myofem::scene
