#pragma once
/// @file multi_muscle_split.hpp
/// MultiMuscleSystem's force split into its linear part and the rest
/// (solve/linear_force_split.hpp), as MuscleSystem splits one muscle's:
/// K_0, C_0 and f_0 are the muscles' own, block-diagonal in the state's
/// layout (zero in a dynamic joint's row); the remainder is each muscle's
/// remainder (fibers, tendons, colliders, a nonlinear material's elasticity)
/// plus what couples them (the contact between the muscles, the joint).
/// With it the reduced model projects a linear material's stiffness once
/// (r x r) instead of evaluating K u on every mesh at each step.

#include <Eigen/Core>

#include <memory>
#include <vector>

#include "model/multi_muscle_system.hpp"
#include "solve/linear_force_split.hpp"

namespace myofem::model {

class MultiMuscleSplit : public solve::LinearForceSplit {
 public:
  /// Keeps a reference to the system (it must outlive this).
  /// @param[in] same_linear_part if not null, a split of a system with the same
  ///   muscles' linear parts (another activation): its matrices are shared, not rebuilt
  explicit MultiMuscleSplit(const MultiMuscleSystem& system, const MultiMuscleSplit* same_linear_part = nullptr);

  const solve::SparseMatrix& linear_stiffness() const override { return m_linear->stiffness; }
  const solve::SparseMatrix& linear_damping() const override { return m_linear->damping; }
  const Eigen::VectorXd& constant_force() const override { return m_linear->force; }
  void remainder_force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                       Eigen::VectorXd& force) const override;
  void remainder_tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                          solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const override;

 private:
  struct LinearPart {
    solve::SparseMatrix stiffness, damping;
    Eigen::VectorXd force;
  };
  const MultiMuscleSystem& m_system;
  std::shared_ptr<const LinearPart> m_linear;
  // scratch, per muscle
  mutable std::vector<solve::SparseMatrix> m_stiffness, m_damping;
  mutable std::vector<Eigen::VectorXd> m_force;
  mutable std::vector<Eigen::Triplet<double>> m_entries;
};

}  // namespace myofem::model
