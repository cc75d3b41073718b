// myofem static SCENE [--csv F]: the equilibrium.

#include "app/commands.hpp"
#include "app/muscles_commands.hpp"
#include "app/prepare_model.hpp"
#include "io/static_output.hpp"
#include "model/static_solution.hpp"
#include "util/progress.hpp"

namespace myofem::app {

void run_static(const StaticRequest& request, std::ostream& log) {
  Opening opening;
  opening.scene_path = request.scene_path;
  opening.outputs = {request.csv_path};
  opening.model_until = at_start;
  const Prepared prepared = prepare_model(opening);
  const model::Model& model = model_of(prepared);
  if (model.has_muscles()) return run_muscles_static(prepared.scene, model, request.csv_path, log);
  const model::StaticSolution solution = [&] {
    progress::Task task("static equilibrium", 1.0, "of the loads", log);  // the load steps report to it
    model::StaticSolution solved = model::solve_static(model);
    task.report(1.0);
    return solved;
  }();
  io::write_static_report(model, solution, log);
  if (!request.csv_path.empty())
    io::static_displacement_table(model.body->mesh(), solution.displacement).write_file(request.csv_path);
}

}  // namespace myofem::app
