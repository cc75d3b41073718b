#include "model/clip_recording.hpp"

namespace myofem::model {

ClipRecording record_clip(const Dynamics& dynamics, const scene::Scene& scene, const FrameClip& clip) {
  ClipRecording recording;
  const std::size_t num_frames = clip.times.size();
  recording.stats = dynamics.integrate(
      scene.simulation.integrator, scene.simulation.duration, clip.interval,
      [&](double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
        if (recording.frames.size() < num_frames) recording.frames.push_back(dynamics.sample(t, u, v));
      },
      clip.times.back());
  return recording;
}

}  // namespace myofem::model
