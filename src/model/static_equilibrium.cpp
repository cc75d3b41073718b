#include "model/static_equilibrium.hpp"

#include <algorithm>
#include <string>

#include "solve/continuation_equilibrium.hpp"
#include "solve/linear_static.hpp"
#include "solve/newton_equilibrium.hpp"
#include "util/errors.hpp"
#include "util/number_format.hpp"
#include "util/progress.hpp"

namespace myofem::model {

bool is_linear_elastic(const Model& model) {
  return !model.fibers && model.tendons.num_tendons() == 0 && !model.operators->nonlinear && !model.contact;
}

Eigen::VectorXd static_equilibrium(const Model& model, double activation) {
  const fem::ElasticBody& body = *model.body;
  if (is_linear_elastic(model))
    return body.dofs().restrict(solve::solve_linear_static(body, model.operators->external_force,
                                                           Eigen::VectorXd::Zero(body.dofs().num_full())));
  Eigen::VectorXd free = Eigen::VectorXd::Zero(body.dofs().num_free());
  solve::NewtonOptions newton;
  newton.force_scale = std::max({1.0, model.max_isometric_force, model.operators->external_force.norm()});
  auto solve_at = [&](double load, const Eigen::VectorXd& guess) {
    ElasticOperators scaled = *model.operators;
    scaled.external_force *= load;
    MuscleSystem system(body, scaled, model.fibers, model.tendons,
                               muscle::Activation(muscle::PiecewiseLinear::constant(load * activation)));
    system.set_contact(model.contact);
    return solve::solve_equilibrium(system, 0.0, guess, newton).displacement;
  };
  double load = 0.0, increment = 0.1;
  while (load < 1.0) {
    const double next = std::min(1.0, load + increment);
    try {
      free = solve_at(next, free);
      load = next;
      progress::report(load);
      increment = std::min(0.25, 1.5 * increment);
    } catch (const SolverError& e) {
      increment *= 0.5;
      if (increment < 1.0 / 1024) {
        // e.g. slack tendons holding a free body: a singular tangent at the
        // start; continuation from the last equilibrium to the full loads
        try {
          const MuscleSystem system = model.system_with_activation(activation);
          return solve::solve_equilibrium_by_continuation(system, 0.0, free, newton).displacement;
        } catch (const SolverError&) {
        }
        throw SolverError("static: no equilibrium beyond load factor " + format_number(load) + ": " + e.what());
      }
    }
  }
  return free;
}

JointedEquilibrium jointed_static_equilibrium(const Model& model, double activation) {
  const JointedMuscleSystem system = model.jointed(model.system_with_activation(activation));
  solve::NewtonOptions newton;
  newton.force_scale = std::max({1.0, model.max_isometric_force, model.operators->external_force.norm()});
  Eigen::VectorXd guess = Eigen::VectorXd::Zero(system.size());
  try {
    guess.head(system.num_muscle_dofs()) = static_equilibrium(model, activation);
  } catch (const SolverError&) {
    // the muscle alone may have no equilibrium (its end hangs free): start at rest
  }
  Eigen::VectorXd state;
  try {
    state = solve::solve_equilibrium(system, 0.0, guess, newton).displacement;
  } catch (const SolverError&) {
    try {
      state = solve::solve_equilibrium_by_continuation(system, 0.0, guess, newton).displacement;
    } catch (const SolverError& e) {
      throw SolverError(std::string("static: no equilibrium of the muscle and the [joint]: ") + e.what());
    }
  }
  return {state.head(system.num_muscle_dofs()), system.angle(state)};
}

Equilibrium model_equilibrium(const Model& model, double activation) {
  if (model.joint && model.joint->dynamic) {
    JointedEquilibrium jointed = jointed_static_equilibrium(model, activation);
    return {std::move(jointed.displacement), jointed.angle};
  }
  return {static_equilibrium(model, activation), std::nullopt};
}

}  // namespace myofem::model
