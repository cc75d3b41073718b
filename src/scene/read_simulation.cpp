#include <string>

#include "scene/table_readers.hpp"

namespace myofem::scene {

SimulationSettings read_simulation(TableReader& table) {
  SimulationSettings sim;
  IntegratorOptions& cvode = sim.integrator;
  sim.duration = table.positive_number("duration", sim.duration);
  sim.output_interval = table.positive_number("output_interval", sim.output_interval);
  cvode.rtol = table.positive_number("rtol", cvode.rtol);
  if (cvode.rtol >= 1.0) table.fail("rtol", "must be below 1 (a relative error)");
  cvode.atol = table.positive_number("atol", cvode.atol);
  cvode.max_step = table.number("max_step", cvode.max_step);
  if (cvode.max_step < 0.0) table.fail("max_step", "must be >= 0");
  cvode.max_num_steps = table.integer("max_num_steps", cvode.max_num_steps);
  if (cvode.max_num_steps < 1) table.fail("max_num_steps", "must be >= 1");
  cvode.method = table.choice("method", cvode.method);
  cvode.linear_solver = table.choice("linear_solver", cvode.linear_solver);
  sim.mass_matrix = table.choice("mass_matrix", sim.mass_matrix);
  if (table.has("atol_velocity")) cvode.atol_velocity = table.positive_number("atol_velocity");
  cvode.newton_matrix = table.choice("newton_matrix", cvode.newton_matrix);
  // the solver's tuning: 0 (absent) leaves CVODE's own choice
  if (table.has("max_steps_between_setups")) {
    cvode.max_steps_between_setups = table.integer("max_steps_between_setups", 0);
    if (cvode.max_steps_between_setups < 1) table.fail("max_steps_between_setups", "must be >= 1");
  }
  if (table.has("max_steps_between_jacobians")) {
    cvode.max_steps_between_jacobians = table.integer("max_steps_between_jacobians", 0);
    if (cvode.max_steps_between_jacobians < 1) table.fail("max_steps_between_jacobians", "must be >= 1");
  }
  if (table.has("max_gamma_change")) cvode.max_gamma_change = table.positive_number("max_gamma_change");
  if (table.has("max_newton_iterations")) {
    cvode.max_newton_iterations = static_cast<int>(table.integer("max_newton_iterations", 0));
    if (cvode.max_newton_iterations < 1) table.fail("max_newton_iterations", "must be >= 1");
  }
  const bool bdf = cvode.method == IntegratorOptions::Method::bdf;
  if (table.has("max_order")) {
    cvode.max_order = static_cast<int>(table.integer("max_order", 0));
    const int highest = bdf ? 5 : 12;
    if (cvode.max_order < 1 || cvode.max_order > highest)
      table.fail("max_order", "must be a whole number from 1 to " + std::to_string(highest) + " for " +
                                  std::string(choice_name(cvode.method)));
  }
  cvode.stability_limit_detection = table.boolean("stability_limit_detection", cvode.stability_limit_detection);
  if (cvode.stability_limit_detection && !bdf)
    table.fail("stability_limit_detection", "applies to method = \"bdf\" only");
  return sim;
}

}  // namespace myofem::scene
