#pragma once
/// @file overlay_content.hpp
/// What [render] overlay draws over each frame: the time and the activation
/// as text, and a live plot of one column `simulate` writes (the muscle
/// force by default) against the clip's time, its cursor at the frame's time.
/// The plot's values come from the clip's samples, as `simulate` computes
/// that column from the state.

#include <string>
#include <vector>

#include "render/overlay.hpp"
#include "model/model.hpp"
#include "scene/scene.hpp"
#include "model/trajectory_sample.hpp"

namespace myofem::app {

/// The column the overlay plots: the scene's overlay_plot, else force_dyn
/// where a tendon measures the muscle force, activation with a [muscle], none.
scene::OverlayPlot overlay_column(const scene::Scene& scene);

class OverlayContent {
 public:
  /// Keeps references (they must outlive this). Throws InputError at the
  /// overlay_plot line for a column the scene does not have (force_dyn
  /// without a measured tendon, elbow_angle_deg without a [joint],
  /// penetration_cm without a [[collider]]).
  /// @param[in] model a model of the scene (a summary one suffices): its tendons and colliders
  OverlayContent(const scene::Scene& scene, const model::Model& model);

  bool active() const { return m_enabled; }
  /// Whether a plot is drawn (it needs the whole clip).
  bool plots() const { return m_enabled && m_column != scene::OverlayPlot::none; }
  /// The column plotted.
  scene::OverlayPlot column() const { return m_column; }

  /// The plotted column's value at a sample, in its units.
  double value(const model::TrajectorySample& sample) const;
  /// Takes the clip's samples for the plot (its curve and its axes).
  void set_clip(const std::vector<model::TrajectorySample>& samples);
  /// The overlay at a sample (empty when not active).
  render::Overlay at(const model::TrajectorySample& sample) const;

 private:
  const scene::Scene& m_scene;
  const model::Model& m_model;
  bool m_enabled = false;
  scene::OverlayPlot m_column;
  std::vector<int> m_nset;  // ux, uy, uz: the mean over these nodes
  render::Plot m_plot;      // the curve and axes, the cursor set per frame
};

}  // namespace myofem::app
