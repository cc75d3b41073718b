#pragma once
/// @file frame_clip.hpp
/// The frames of a scene's clip: one every 1/fps seconds of [render] fps
/// from t = 0 through [simulation] duration, at exactly the times
/// solve::integrate_trajectory delivers them (so a cache made by `simulate`
/// holds the states `render` draws).

#include <vector>

#include "scene/scene.hpp"

namespace myofem::model {

struct FrameClip {
  double interval = 0.0;      ///< 1 / fps, s
  std::vector<double> times;  ///< frame k's time, s; times[0] = 0
  long size() const { return static_cast<long>(times.size()); }
};

FrameClip frame_clip(const scene::Scene& scene);

}  // namespace myofem::model
