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

#include "model/model.hpp"
#include "model/muscle_system.hpp"
#include "scene/scene.hpp"
#include "solve/cvode_integrator.hpp"

namespace myofem::model {

/// Made by quick_release_protocol from the scene: the defaults are
/// scene::QuickReleaseSpec's and [simulation]'s, not this struct's.
struct QuickReleaseProtocol {
  double release_time = 0.0;      ///< s
  double shortening = 0.0;        ///< cm, the stop's distance from the rest length
  double release_duration = 0.0;  ///< s the stop takes to get there
  double duration = 0.0;          ///< s of simulated time
  double output_interval = 0.0;   ///< s
};

struct QuickReleaseSample {
  double time;         ///< s
  double force;        ///< on the clamp, dyne
  double length_norm;  ///< muscle length / rest length
};

/// The scene's [quick_release] (QuickReleaseSpec's defaults where it has none)
/// over its [simulation] duration, one sample per output_interval.
QuickReleaseProtocol quick_release_protocol(const scene::Scene& scene);

/// The model's muscle with the fibers' force-velocity switched off: the
/// paper's comparison, a released muscle ringing like a plucked string. Like
/// the experiment's own system it keeps the scene's activation; it has no
/// contact (the experiment is of the muscle alone).
MuscleSystem without_force_velocity(const Model& model);

/// Runs the protocol; the clamp group's own motion is replaced by it.
/// @param[out] stats CVODE's counters (may be null)
std::vector<QuickReleaseSample> run_quick_release(const MuscleSystem& system, int clamp_group,
                                                  const QuickReleaseProtocol& protocol,
                                                  const solve::IntegratorOptions& options, solve::IntegratorStats* stats);

}  // namespace myofem::model
