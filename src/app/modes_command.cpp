// myofem modes SCENE [--count N] [--csv F] [--damped] [--spectrum] [--activation A | --time T] [--elastic]

#include <iostream>

#include "app/commands.hpp"
#include "app/prepare_model.hpp"
#include "io/modes_output.hpp"
#include "model/model_modes.hpp"
#include "util/errors.hpp"

namespace myofem::app {

void run_modes(const ModesRequest& request, std::ostream& out) {
  Opening opening;
  opening.scene_path = request.scene_path;
  opening.outputs = {request.csv_path};
  opening.model_until = [time = request.time.value_or(0.0)](const scene::Scene&) { return time; };
  const Prepared prepared = prepare_model(opening);
  model::ModesQuery query;
  query.count = request.count;
  query.activation = request.activation;
  query.damped = request.damped || request.spectrum;
  query.elastic_only = request.elastic_only;
  query.time = request.time;
  const model::ModelModes modes = model::model_modes(prepared.scene, model_of(prepared), query);
  // the plain listing keeps the contract's format (mode frequency_hz rows):
  // what was linearised goes to stderr there, to the annotated listing otherwise
  io::write_modes_listing(modes, query.damped, request.spectrum, out, std::cerr);
  if (!request.csv_path.empty()) io::modes_table(modes, query.damped, ',').write_file(request.csv_path);
}

}  // namespace myofem::app
