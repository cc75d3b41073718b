#pragma once
/// @file slack_tendon_tangent.hpp
/// A muscle system whose tangent stiffness gives each slack tendon a floor
/// stiffness along its line, for the Newton steps of the equilibrium a
/// reduced basis is linearised about; its force is the muscle's own, so the
/// equilibrium those steps reach is the same.
///
/// Why: a slack tendon has no stiffness in the exact tangent, so a Newton
/// step leaves its node free and the soft tissue lets it run far; the
/// tendon then catches it and the step is mostly wasted. The tendons of an
/// end share its load statically indeterminately and go slack and taut
/// from one iterate to the next, like contacts: measured on the 8x8x32 box
/// (81 tendons an end), 26 full Newton steps crawled at residuals of
/// 700-4,000 dyne. Stiffer on the slack side, a step stops short and the
/// Galerkin solve in the grown basis scales it: 11 steps. The floor, a tenth
/// of the toe's slope c1 F0 / l_slack, was the best of 0.1, 0.5, 1 and 2
/// (README, Benchmarks).

#include "model/muscle_system.hpp"
#include "solve/second_order_system.hpp"

namespace myofem::model {

class SlackTendonTangent : public solve::SecondOrderSystem {
 public:
  /// The tendons' floor stiffness as a fraction of their toe slope.
  static constexpr double default_fraction = 0.1;

  /// @param[in] muscle reference kept (it must outlive this)
  explicit SlackTendonTangent(const MuscleSystem& muscle, double fraction = default_fraction)
      : m_muscle(muscle), m_fraction(fraction) {}

  int size() const override { return m_muscle.size(); }
  const solve::SparseMatrix& mass() const override { return m_muscle.mass(); }
  void force(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
             Eigen::VectorXd& force) const override {
    m_muscle.force(time, displacement, velocity, force);
  }
  /// The muscle's tangents, plus the floor of every tendon below it.
  void tangents(double time, const Eigen::VectorXd& displacement, const Eigen::VectorXd& velocity,
                solve::SparseMatrix& stiffness, solve::SparseMatrix& damping) const override;
  bool symmetric_tangents() const override { return m_muscle.symmetric_tangents(); }

  /// How many tendons the floor stiffens at this state: 0, and tangents()
  /// are the muscle's own, bit for bit.
  int num_floored(double time, const Eigen::VectorXd& displacement) const;

 private:
  const MuscleSystem& m_muscle;
  double m_fraction;
};

}  // namespace myofem::model
