#pragma once
/// @file quick_release.hpp
/// Gasser and Hill's quick-release experiment as the paper simulates it
/// (section 5.2, Fig. 14): the muscle, activated and held isometric at rest
/// length, is released against no load and shortens onto a stop; the force
/// drops and then recovers slowly toward the isometric force of the new
/// length. The release is the clamp's tendons paying out `shortening` of
/// slack in `release_duration`, faster than the muscle can follow: they go
/// slack until the muscle's end arrives at the stop, `shortening` nearer the
/// bone, where they pull again.

#include <vector>

#include "model/muscle_system.hpp"
#include "solve/cvode_integrator.hpp"

namespace myofem::model {

struct QuickReleaseProtocol {
  double release_time = 0.3;        ///< s
  double shortening = 1.3;          ///< cm, the stop's distance from the rest length
  double release_duration = 1e-3;   ///< s the stop takes to get there
  double duration = 1.0;            ///< s of simulated time
  double output_interval = 1e-3;    ///< s
};

struct QuickReleaseSample {
  double time;         ///< s
  double force;        ///< on the clamp, dyne
  double length_norm;  ///< muscle length / rest length
};

/// Runs the protocol; the clamp group's own motion is replaced by it.
/// @param[out] stats CVODE's counters (may be null)
std::vector<QuickReleaseSample> run_quick_release(const MuscleSystem& system, int clamp_group,
                                                  const QuickReleaseProtocol& protocol,
                                                  const solve::IntegratorOptions& options, solve::IntegratorStats* stats);

}  // namespace myofem::model
