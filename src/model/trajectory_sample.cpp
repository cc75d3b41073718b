#include "model/trajectory_sample.hpp"

#include "util/profiler.hpp"

namespace myofem::model {

TrajectorySample sample_state(const MuscleSystem& system, double time, const Eigen::VectorXd& displacement,
                              const Eigen::VectorXd& velocity) {
  MYOFEM_PROFILE_SCOPE("solve.sample_state");  // per output: applied forces, fiber tensions
  TrajectorySample s;
  s.time = time;
  s.activation = system.activation()(time);
  s.displacement = system.full(displacement);
  s.velocity = system.full(velocity);
  s.force = system.applied_forces(time, displacement, velocity);
  if (const auto& fibers = system.fibers()) {
    const Eigen::VectorXd x = system.positions(displacement);
    s.fiber_force.resize(fibers->num_fibers());
    for (int i = 0; i < fibers->num_fibers(); ++i) s.fiber_force[i] = fibers->state(i, x, s.velocity, s.activation).tension;
  }
  return s;
}

}  // namespace myofem::model
