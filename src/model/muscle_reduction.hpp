#pragma once
/// @file muscle_reduction.hpp
/// The reduction problem (reduction_problem.hpp) of one muscle: the muscle
/// alone, or with a dynamic [joint]'s body (its angle the last DOF).

#include "model/model.hpp"
#include "model/reduction_problem.hpp"

namespace myofem::model {

class MuscleReduction : public ReductionProblem {
 public:
  /// Keeps a reference to the model (it must outlive this); requires model.reduction.
  explicit MuscleReduction(const Model& model) : m_model(model) {}

  const scene::ReductionSettings& settings() const override { return *m_model.reduction; }
  /// correction_loads.hpp's, with a dynamic joint padded with its angle and joined by a torque on it.
  Eigen::MatrixXd correction_loads(const Eigen::VectorXd& state) const override;
  double force_scale() const override;
  bool has_fibers() const override { return m_model.fibers.has_value(); }
  ActiveSystem at_full_activation() const override;
  Eigen::VectorXd static_equilibrium() const override;
  double extent() const override;
  std::vector<double> loading_kinks(double duration) const override;
  const Model* single_muscle() const override { return &m_model; }

 private:
  bool jointed() const { return m_model.joint && m_model.joint->dynamic; }
  const Model& m_model;
};

}  // namespace myofem::model
