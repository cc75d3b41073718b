#include "model/muscles_reduction.hpp"

#include <algorithm>

#include "model/correction_loads.hpp"
#include "model/muscle_contact_loads.hpp"
#include "model/muscles_dynamics.hpp"
#include "model/muscles_equilibrium.hpp"

namespace myofem::model {

namespace {

void append(Eigen::MatrixXd& loads, const Eigen::MatrixXd& more) {
  if (more.cols() == 0) return;
  loads.conservativeResize(Eigen::NoChange, loads.cols() + more.cols());
  loads.rightCols(more.cols()) = more;
}

}  // namespace

Eigen::MatrixXd MusclesReduction::correction_loads(const Eigen::VectorXd& state) const {
  const MultiMuscleSystem& system = m_system;
  Eigen::MatrixXd out(system.size(), 0);
  for (int i = 0; i < system.num_muscles(); ++i) {
    const CorrectionLoads own = model::correction_loads(m_model.muscles[i], system.part(i, state));
    Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(system.size(), own.loads.cols());
    padded.middleRows(system.dof_offset(i), system.muscle(i).size()) = own.loads;
    append(out, padded);
  }
  append(out, muscle_contact_loads(system, state).loads);
  if (system.joint()) {
    Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(system.size(), 1);
    torque(system.joint_dof(), 0) = 1.0;
    append(out, torque);
    // each muscle's insertion tendons: a unit pull on each of their nodes toward the insertion
    const Eigen::VectorXd x = system.positions(state);
    const auto& joint = *system.joint();
    for (const MuscleInsertion& insertion : joint.insertions) {
      const Eigen::Vector3d p = joint.body.joint.point(insertion.insertion, system.angle(state));
      const fem::DofMap& dofs = system.muscle(insertion.muscle).body().dofs();
      Eigen::MatrixXd pull = Eigen::MatrixXd::Zero(system.size(), 1);
      for (int node : insertion.nodes) {
        const Eigen::Vector3d toward = p - x.segment<3>(3 * (system.node_offset(insertion.muscle) + node));
        if (!(toward.norm() > 0.0)) continue;
        for (int d = 0; d < 3; ++d) {
          const int free = dofs.free_index(3 * node + d);
          if (free >= 0) pull(system.dof_offset(insertion.muscle) + free, 0) += toward.normalized()[d];
        }
      }
      if (pull.squaredNorm() > 0.0) append(out, pull);
    }
  }
  return out;
}

double MusclesReduction::force_scale() const {
  double scale = 1.0;
  for (const Model& m : m_model.muscles)
    scale = std::max({scale, m.max_isometric_force, m.operators->external_force.norm()});
  return scale;
}

bool MusclesReduction::has_fibers() const {
  return std::any_of(m_model.muscles.begin(), m_model.muscles.end(), [](const Model& m) { return m.fibers.has_value(); });
}

ActiveSystem MusclesReduction::at_full_activation() const {
  ActiveSystem out;
  auto system = std::make_shared<const MultiMuscleSystem>(m_model.muscles_system_with_activation(1.0));
  out.split_owner = std::make_shared<const MultiMuscleSplit>(*system, &m_split);
  out.split = out.split_owner.get();
  out.system = std::move(system);
  return out;
}

Eigen::VectorXd MusclesReduction::static_equilibrium() const { return muscles_static_equilibrium(m_model); }

double MusclesReduction::extent() const {
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = Eigen::Vector3d::Constant(-1e300);
  for (const Model& m : m_model.muscles) {
    const auto& nodes = m.body->mesh().nodes;
    low = low.cwiseMin(nodes.colwise().minCoeff().transpose());
    high = high.cwiseMax(nodes.colwise().maxCoeff().transpose());
  }
  return (high - low).norm();
}

std::vector<double> MusclesReduction::loading_kinks(double duration) const {
  return muscles_loading_kinks(m_system, duration);
}

}  // namespace myofem::model
