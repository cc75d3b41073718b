#include "model/muscles_equilibrium.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "solve/continuation_equilibrium.hpp"
#include "solve/newton_equilibrium.hpp"
#include "util/errors.hpp"

namespace myofem::model {

Eigen::VectorXd muscles_static_equilibrium(const Model& model, std::optional<double> activation) {
  std::vector<ElasticOperators> scaled;
  solve::NewtonOptions newton;
  newton.force_scale = 1.0;
  for (const Model& m : model.muscles)
    newton.force_scale = std::max({newton.force_scale, m.max_isometric_force, m.operators->external_force.norm()});
  Eigen::VectorXd state = Eigen::VectorXd::Zero(model.muscles_system_at_rest(0.0, scaled, activation).size());
  double load = 0.0, increment = 0.1;
  while (load < 1.0) {
    const double next = std::min(1.0, load + increment);
    try {
      const MultiMuscleSystem system = model.muscles_system_at_rest(next, scaled, activation);
      state = solve::solve_equilibrium(system, 0.0, state, newton).displacement;
      load = next;
      increment = std::min(0.25, 1.5 * increment);
    } catch (const SolverError& e) {
      increment *= 0.5;
      if (increment < 1.0 / 1024) {
        // a body nothing holds yet (slack tendons, a swinging joint):
        // continuation from the last equilibrium to the full loads
        try {
          const MultiMuscleSystem system = model.muscles_system_at_rest(1.0, scaled, activation);
          return solve::solve_equilibrium_by_continuation(system, 0.0, state, newton).displacement;
        } catch (const SolverError&) {
        }
        char factor[40];
        std::snprintf(factor, sizeof factor, "%.12g", load);
        throw SolverError(std::string("static: no equilibrium of the muscles beyond load factor ") + factor + ": " +
                          e.what());
      }
    }
  }
  return state;
}

}  // namespace myofem::model
