#pragma once
/// @file trajectory_sample.hpp
/// What one simulated instant shows, on all nodes: the state and the forces
/// derived from it. `render` draws frames from these, `simulate --cache`
/// stores them and `export` writes them out, so every path sees the same values.

#include <Eigen/Core>

#include "model/muscle_system.hpp"

namespace myofem::model {

struct TrajectorySample {
  double time = 0.0;            ///< s
  double activation = 0.0;      ///< a(t)
  Eigen::VectorXd displacement; ///< full 3n (zero at fixed DOFs), cm
  Eigen::VectorXd velocity;     ///< full 3n, cm/s
  Eigen::VectorXd force;        ///< full 3n applied nodal forces (the arrows'), dyne
  Eigen::VectorXd fiber_force;  ///< one tension per fiber, dyne (empty without a muscle)
  /// rad: the angle of a dynamic [joint] (a state, stored in the trajectory
  /// cache). A kinematic joint's angle follows from the displacement.
  double joint_angle = 0.0;
  double joint_rate = 0.0;      ///< rad/s: a dynamic joint's angular velocity
};

/// The sample at free-DOF state (u, v) at `time`.
TrajectorySample sample_state(const MuscleSystem& system, double time, const Eigen::VectorXd& displacement,
                              const Eigen::VectorXd& velocity);

}  // namespace myofem::model
