#pragma once
/// @file clip_recording.hpp
/// The render clip simulated from rest and kept whole: one sample per frame,
/// what `simulate --cache` stores and `render --from-cache` draws.

#include <vector>

#include "model/dynamics.hpp"
#include "model/frame_clip.hpp"
#include "model/trajectory_sample.hpp"
#include "scene/scene.hpp"
#include "solve/cvode_integrator.hpp"

namespace myofem::model {

struct ClipRecording {
  std::vector<TrajectorySample> frames;  ///< frame k at clip.times[k]
  solve::IntegratorStats stats;
};

/// Integrates `dynamics` with the scene's [simulation] settings through the
/// clip's last frame, on the steps of a full run. Throws SolverError when
/// the integration fails (nothing is kept).
ClipRecording record_clip(const Dynamics& dynamics, const scene::Scene& scene, const FrameClip& clip);

}  // namespace myofem::model
