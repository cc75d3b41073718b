#pragma once
/// @file movie_look.hpp
/// Everything a frame shows beyond its state, decided for the whole clip:
/// the camera (the default framing of the muscle over the clip, the keys,
/// follow and orbit), the ground, the field's colours over a fixed range,
/// and the overlay with its live plot. What depends on the whole clip is
/// computed once from all its samples, so any frame range (a render farm's
/// share, a cached re-render) draws the very same frames.

#include <optional>
#include <vector>

#include "app/camera_path.hpp"
#include "app/frame_assembly.hpp"
#include "app/overlay_content.hpp"
#include "app/surface_fields.hpp"
#include "model/model.hpp"
#include "scene/scene.hpp"
#include "model/trajectory_sample.hpp"

namespace myofem::app {

/// Whether a frame's look depends on the whole clip: the [camera] leaves the
/// eye or the target to the framing (and no key gives both), the ground
/// height is left to the clip, the camera follows the muscle, a field's
/// range is left to the clip, or the overlay plots a column. Then `render`
/// simulates the whole clip before it draws its first frame; otherwise it
/// draws each frame as soon as it is simulated.
bool needs_whole_clip(const scene::Scene& scene);

class MovieLook {
 public:
  /// Keeps references to the scene and the assembly (they must outlive this).
  /// @param[in] clip the clip's samples from frame 0 on, in order: all of
  ///   them when needs_whole_clip (fewer after a failure: the clip so far),
  ///   else ignored (may be empty)
  /// Throws InputError for settings the scene cannot show (see SurfaceFields, OverlayContent).
  MovieLook(const scene::Scene& scene, const FrameAssembly& assembly, const std::vector<model::TrajectorySample>& clip);

  /// The look of clip frame `frame`, whose sample is `sample`.
  FrameLook at(long frame, const model::TrajectorySample& sample) const;

  /// The default view (before keys, follow and orbit).
  const View& base_view() const { return m_view; }

 private:
  const scene::Scene& m_scene;
  const FrameAssembly& m_assembly;
  std::optional<model::Model> m_model;  // a summary model, for fields and the plot
  std::optional<SurfaceFields> m_fields;
  std::optional<OverlayContent> m_overlay;
  View m_view;
  std::optional<CameraPath> m_camera;
};

}  // namespace myofem::app
