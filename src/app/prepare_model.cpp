#include "app/prepare_model.hpp"

#include "app/huge_page_relaunch.hpp"
#include "util/atomic_file.hpp"
#include "util/errors.hpp"

namespace myofem::app {

Prepared prepare_model(const Opening& opening) {
  for (const std::string& path : opening.outputs)
    if (!path.empty()) check_writable(path);
  Prepared prepared{scene::load_scene(opening.scene_path), std::nullopt};
  scene::Scene& scene = prepared.scene;
  if (opening.check_scene) opening.check_scene(scene);
  if (!opening.needs_muscle_and_tendons.empty()) {
    const std::string& command = opening.needs_muscle_and_tendons;
    if (!scene.muscle) throw InputError(opening.scene_path, 0, command + " needs a [muscle] table");
    if (scene.tendons.size() < 2)
      throw InputError(opening.scene_path, 0, command + " needs two [[tendon]] groups (bone and clamp)");
  }
  if (opening.relaunch) relaunch_if_large(scene.mesh.num_dofs());
  if (opening.model_until) prepared.model.emplace(model::build_model(scene, opening.model_until(scene), opening.parts));
  return prepared;
}

}  // namespace myofem::app
