#pragma once
/// @file trajectory.hpp
/// Runs a second-order system through time with CVODE and hands the state to
/// a callback at evenly spaced output times (from CVODE's dense output, never
/// by forcing steps onto them). Integration restarts at every kink of the
/// loading the caller names, where the right-hand side is not smooth:
/// stepping across one would cost error-test failures.

#include <Eigen/Core>

#include <functional>
#include <vector>

#include "solve/cvode_integrator.hpp"

namespace myofem::solve {

/// Called at each output time with the free-DOF state.
using OutputCallback = std::function<void(double time, const Eigen::VectorXd& displacement,
                                          const Eigen::VectorXd& velocity)>;

/// Integrates from rest (u = v = 0) at t = 0 to `duration`, calling `output`
/// at t = 0, interval, 2 interval, ... <= duration (and at `duration`),
/// restarting at the given kinks (times in (0, duration), sorted).
/// With `until` < duration it stops after the last output at or before
/// `until`, on exactly the steps a full run takes (the stop times stay
/// those of the full run), so partial runs reproduce full ones bit for bit.
/// Throws SolverError with the simulated time when the integration fails;
/// outputs already delivered stay delivered.
/// @return CVODE's counters
IntegratorStats integrate_trajectory(const SecondOrderSystem& system, const std::vector<double>& kinks,
                                     const IntegratorOptions& options, double duration, double interval,
                                     const OutputCallback& output, double until = 1e300);
/// The output times after t = 0 that integrate_trajectory uses: interval,
/// 2 interval, ... <= duration, and duration itself when it is off the grid.
std::vector<double> output_times(double duration, double interval);

}  // namespace myofem::solve
