#include "model/slack_tendon_tangent.hpp"

#include "fem/nodal_block_writer.hpp"

namespace myofem::model {

void SlackTendonTangent::tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                                  solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const {
  m_muscle.tangents(time, displacement, velocity, stiffness, damping);
  // only where a tendon is below the floor: otherwise the muscle's tangent is left as it is
  if (num_floored(time, displacement) == 0) return;
  fem::NodalBlockWriter writer(m_muscle.body().dofs(), stiffness);
  m_muscle.tendons().add_slack_stiffness(m_muscle.positions(displacement), time, m_fraction, writer);
}

int SlackTendonTangent::num_floored(double time, const Eigen::VectorXd& displacement) const {
  // into a scratch matrix: the count alone
  solve::SparseMatrix scratch(m_muscle.mass().rows(), m_muscle.mass().cols());
  fem::NodalBlockWriter writer(m_muscle.body().dofs(), scratch);
  return m_muscle.tendons().add_slack_stiffness(m_muscle.positions(displacement), time, m_fraction, writer);
}

}  // namespace myofem::model
