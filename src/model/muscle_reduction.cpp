#include "model/muscle_reduction.hpp"

#include <algorithm>

#include "model/correction_loads.hpp"
#include "model/muscle_trajectory.hpp"
#include "model/static_equilibrium.hpp"

namespace myofem::model {

Eigen::MatrixXd MuscleReduction::correction_loads(const Eigen::VectorXd& state) const {
  const int muscle_dofs = m_model.body->dofs().num_free();
  const CorrectionLoads loads = model::correction_loads(m_model, state.head(muscle_dofs));
  if (!jointed()) return loads.loads;
  const Eigen::Index size = state.size();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(size, loads.loads.cols() + 1);
  out.topLeftCorner(muscle_dofs, loads.loads.cols()) = loads.loads;
  out(size - 1, loads.loads.cols()) = 1.0;  // a torque on the joint
  return out;
}

double MuscleReduction::force_scale() const {
  return std::max({1.0, m_model.max_isometric_force, m_model.operators->external_force.norm()});
}

ActiveSystem MuscleReduction::at_full_activation() const {
  ActiveSystem out;
  if (jointed()) {
    out.system = std::make_shared<const JointedMuscleSystem>(m_model.jointed(m_model.system_with_activation(1.0)));
    return out;
  }
  auto muscle = std::make_shared<const MuscleSystem>(m_model.system_with_activation(1.0));
  out.split = muscle.get();
  out.system = std::move(muscle);
  return out;
}

Eigen::VectorXd MuscleReduction::static_equilibrium() const {
  const double activation = m_model.activation ? (*m_model.activation)(0.0) : 0.0;
  if (!jointed()) return model::static_equilibrium(m_model, activation);
  const JointedEquilibrium equilibrium = jointed_static_equilibrium(m_model, activation);
  Eigen::VectorXd state(equilibrium.displacement.size() + 1);
  state << equilibrium.displacement, equilibrium.angle - m_model.joint->initial_angle;
  return state;
}

double MuscleReduction::extent() const {
  const auto& nodes = m_model.body->mesh().nodes;
  return (nodes.colwise().maxCoeff() - nodes.colwise().minCoeff()).norm();
}

std::vector<double> MuscleReduction::loading_kinks(double duration) const {
  return model::loading_kinks(m_model.system(), duration);
}

}  // namespace myofem::model
