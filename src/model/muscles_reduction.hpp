#pragma once
/// @file muscles_reduction.hpp
/// The reduction problem (reduction_problem.hpp) of a scene of several
/// muscles: MultiMuscleSystem, its state [u_1; ...; u_m] (then a dynamic
/// joint's coordinate). The correction loads are each muscle's own
/// (correction_loads.hpp: gravity, its nodal loads, its fibers at full
/// activation, its tendon groups, its colliders) on its DOFs, each muscle
/// pushed off each other one ([muscle_contact], muscle_contact_loads.hpp),
/// and with a dynamic joint a torque on it and each muscle's pull toward
/// its insertion.

#include "model/model.hpp"
#include "model/multi_muscle_split.hpp"
#include "model/reduction_problem.hpp"

namespace myofem::model {

class MusclesReduction : public ReductionProblem {
 public:
  /// Keeps references to the model and the system (they must outlive this);
  /// requires model.has_muscles() and model.reduction.
  /// @param[in] split the system's (its linear part is shared with the system at full activation)
  MusclesReduction(const Model& model, const MultiMuscleSystem& system, const MultiMuscleSplit& split)
      : m_model(model), m_system(system), m_split(split) {}

  const scene::ReductionSettings& settings() const override { return *m_model.reduction; }
  Eigen::MatrixXd correction_loads(const Eigen::VectorXd& state) const override;
  double force_scale() const override;
  bool has_fibers() const override;
  ActiveSystem at_full_activation() const override;
  Eigen::VectorXd static_equilibrium() const override;
  double extent() const override;
  std::vector<double> loading_kinks(double duration) const override;

 private:
  const Model& m_model;
  const MultiMuscleSystem& m_system;
  const MultiMuscleSplit& m_split;
};

}  // namespace myofem::model
