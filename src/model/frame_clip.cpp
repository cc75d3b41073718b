#include "model/frame_clip.hpp"

#include <cmath>

#include "solve/trajectory.hpp"

namespace myofem::model {

FrameClip frame_clip(const scene::Scene& scene) {
  FrameClip clip;
  clip.interval = 1.0 / scene.render.fps;
  const double duration = scene.simulation.duration;
  // whole frames only: a duration off the frame grid ends the clip at the frame before it
  const long num_frames = static_cast<long>(std::floor(duration * scene.render.fps * (1.0 + 1e-12))) + 1;
  clip.times.push_back(0.0);
  for (double t : solve::output_times(duration, clip.interval)) {
    if (clip.size() == num_frames) break;
    clip.times.push_back(t);
  }
  return clip;
}

}  // namespace myofem::model
