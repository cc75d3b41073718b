#pragma once
/// @file muscle_trajectory.hpp
/// A muscle system run through time (solve/trajectory.hpp), restarting at
/// the kinks of its loading: the activation's and the tendon anchors'
/// motion knots, where the right-hand side is not smooth.

#include <vector>

#include "model/muscle_system.hpp"
#include "solve/trajectory.hpp"

namespace myofem::model {

/// Times in (0, duration) where the system's loading has a kink, sorted, unique.
std::vector<double> loading_kinks(const MuscleSystem& system, double duration);

/// solve::integrate_trajectory from rest, restarting at loading_kinks(system, duration).
solve::IntegratorStats integrate_trajectory(const MuscleSystem& system, const solve::IntegratorOptions& options,
                                            double duration, double interval, const solve::OutputCallback& output,
                                            double until = 1e300);

}  // namespace myofem::model
