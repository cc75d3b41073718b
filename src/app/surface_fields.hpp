#pragma once
/// @file surface_fields.hpp
/// The field of [render] color_by on the surfaces that ride on the mesh:
/// computed on the FEM mesh's nodes from a sample, carried to each embedded
/// vertex by the same free-form deformation weights as its position
/// (\f$ f(v) = \sum_i N_i(\xi_v) f_i \f$: smooth over the elements), mapped
/// through a perceptual colour map over a fixed range (by default the
/// field's range over the whole clip, so a colour means the same value in
/// every frame), with a colour bar.

#include <Eigen/Core>

#include <array>
#include <optional>
#include <vector>

#include "app/frame_assembly.hpp"
#include "render/overlay.hpp"
#include "model/model.hpp"
#include "scene/scene.hpp"
#include "model/trajectory_sample.hpp"

namespace myofem::app {

class SurfaceFields {
 public:
  /// Keeps references to all three (they must outlive this).
  /// @param[in] model a model of the scene (a summary one suffices): its
  ///   fibers for the fiber fields
  /// Throws InputError at the color_by line for a fiber field without a [muscle].
  SurfaceFields(const scene::Scene& scene, const FrameAssembly& assembly, const model::Model& model);

  /// Whether a field is drawn.
  bool active() const { return m_spec.field != scene::ColorBy::none; }
  /// Whether the range comes from the clip (the scene gives none).
  bool needs_clip() const { return active() && !m_spec.range && m_spec.field != scene::ColorBy::activation; }

  /// #nodes values of the field at a sample (its units: colour_bar's).
  Eigen::VectorXd nodal(const model::TrajectorySample& sample) const;
  /// Sets the range from the field's values on the drawn surfaces over `samples`
  /// (no-op when the scene gives the range): [1 - d, 1 + d] for fiber_stretch
  /// (d its largest |l/l0 - 1|), [0, max] for the others (none is negative).
  void fit_range(const std::vector<model::TrajectorySample>& samples);
  /// The colours of every embedded surface and of the mesh's outer faces at a sample.
  void paint(const model::TrajectorySample& sample, FrameLook& look) const;
  /// The key: map, range, label and units.
  render::ColorBar color_bar() const;

 private:
  /// The field's values at the drawn points of surface `index` (or the outer faces' for -1).
  Eigen::VectorXd surface_values(long index, const Eigen::VectorXd& nodal) const;

  const scene::Scene& m_scene;
  const FrameAssembly& m_assembly;
  const model::Model& m_model;
  scene::FieldSpec m_spec;
  std::array<double, 2> m_range{0.0, 1.0};
  std::vector<int> m_muscle_nodes;  // nodes of the muscle's elements
};

}  // namespace myofem::app
