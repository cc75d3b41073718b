#include "model/static_solution.hpp"

#include "model/dynamics.hpp"
#include "model/static_equilibrium.hpp"

namespace myofem::model {

StaticSolution solve_static(const Model& model) {
  const fem::ElasticBody& body = *model.body;
  // muscle forces or large deformation: Newton, ramping the loads and the t = 0 activation
  Equilibrium equilibrium = model_equilibrium(model, model.activation_at(0.0));
  StaticSolution solution;
  solution.displacement = body.dofs().expand(equilibrium.displacement);
  solution.joint_angle = equilibrium.joint_angle;
  // a kinematic [joint] follows the muscle's end
  if (model.joint && !solution.joint_angle)
    solution.joint_angle = follow_angle(*model.joint_spec, body.mesh().nodes, solution.displacement);
  if (model.contact) {
    const auto& nodes = body.mesh().nodes;
    const auto depths = model.contact->penetrations(Eigen::Map<const Eigen::VectorXd>(nodes.data(), nodes.size()) +
                                                    solution.displacement);
    for (std::size_t i = 0; i < depths.size(); ++i) {
      const contact::Collider& collider = model.contact->colliders()[i];
      solution.penetrations.push_back({collider.name, !collider.surfaces.empty(), depths[i]});
    }
  }
  return solution;
}

}  // namespace myofem::model
