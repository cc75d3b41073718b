// myofem info SCENE: the scene and its model in numbers, as JSON.

#include "app/commands.hpp"
#include "app/muscles_commands.hpp"
#include "app/prepare_model.hpp"
#include "io/model_summary_json.hpp"
#include "model/model_summary.hpp"

namespace myofem::app {

void run_info(const InfoRequest& request, std::ostream& out) {
  Opening opening;
  opening.scene_path = request.scene_path;
  opening.relaunch = false;  // no operators are assembled: a relaunch would cost more than it saves
  opening.model_until = at_start;
  opening.parts = model::ModelParts::summary;
  const Prepared prepared = prepare_model(opening);
  if (model_of(prepared).has_muscles()) return write_muscles_info(request.scene_path, prepared.scene, model_of(prepared), out);
  out << io::model_summary_json(model::summarise(prepared.scene, model_of(prepared))).text() << "\n";
}

}  // namespace myofem::app
