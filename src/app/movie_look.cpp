#include "app/movie_look.hpp"

#include <algorithm>

#include "util/profiler.hpp"

namespace myofem::app {

namespace {

// the muscle's points over the clip are kept to at most about this many
// (every k-th vertex of every frame), which frames it as well
constexpr Eigen::Index max_framing_points = 400000;

/// What the default view frames: the muscle at every frame (and as a
/// following camera sees it), the props at every frame.
FramingGeometry clip_geometry(const scene::Scene& scene, const FrameAssembly& assembly,
                              const std::vector<model::TrajectorySample>& clip, std::vector<Eigen::Vector3d>& centres,
                              std::vector<Eigen::Vector3d>& offsets) {
  FramingGeometry geometry;
  geometry.rest = assembly.rest_points();
  // the key light: the first that casts shadows, in the scene's frame
  const auto key = std::find_if(scene.lights.begin(), scene.lights.end(), [](const scene::LightSpec& l) { return l.shadow; });
  if (key != scene.lights.end()) geometry.key_light = key->direction;
  if (scene.lights.empty()) geometry.key_light = assembly.to_render().transpose() * render::default_lights().front().direction;
  const embed::SurfaceVertices rest_nodes = scene.mesh.nodes;
  geometry.muscle_rest = assembly.muscle_points(rest_nodes);
  if (clip.empty()) return geometry;

  std::vector<embed::SurfaceVertices> frames;
  std::vector<double> times;
  for (const model::TrajectorySample& sample : clip) {
    frames.push_back(assembly.muscle_points(assembly.node_positions(sample)));
    const embed::SurfaceVertices& points = frames.back();
    centres.push_back(points.rows() > 0 ? Eigen::Vector3d(0.5 * (points.colwise().minCoeff() + points.colwise().maxCoeff()).transpose())
                                        : Eigen::Vector3d::Zero());
    times.push_back(sample.time);
  }
  offsets = follow_offsets(scene, times, centres);
  const Eigen::Index per_frame = frames.front().rows();
  const Eigen::Index stride = std::max<Eigen::Index>(1, per_frame * static_cast<Eigen::Index>(frames.size()) / max_framing_points);
  const Eigen::Index kept = (per_frame + stride - 1) / stride;
  geometry.muscle.resize(kept * static_cast<Eigen::Index>(frames.size()), 3);
  geometry.points_per_frame = kept;
  if (!offsets.empty()) geometry.muscle_followed.resize(geometry.muscle.rows(), 3);
  Eigen::Index row = 0;
  for (std::size_t k = 0; k < frames.size(); ++k)
    for (Eigen::Index i = 0; i < per_frame; i += stride, ++row) {
      geometry.muscle.row(row) = frames[k].row(i);
      if (!offsets.empty()) geometry.muscle_followed.row(row) = frames[k].row(i) - offsets[k].transpose();
    }

  // the props: at rest and, on the joint's body, at a few frames over the clip
  std::vector<embed::SurfaceVertices> context;
  std::vector<embed::SurfaceTriangles> triangles(1);
  context.push_back(assembly.context_points(Eigen::Isometry3d::Identity(), &triangles.back()));
  if (scene.joint) {
    constexpr std::size_t num_poses = 8;
    for (std::size_t k = 1; k <= num_poses; ++k) {
      const model::TrajectorySample& sample = clip[(clip.size() - 1) * k / num_poses];
      triangles.emplace_back();
      context.push_back(assembly.context_points(assembly.joint_transform(sample), &triangles.back()));
    }
  }
  Eigen::Index num_context = 0, num_triangles = 0;
  for (std::size_t k = 0; k < context.size(); ++k) {
    num_context += context[k].rows();
    num_triangles += triangles[k].rows();
  }
  geometry.context.resize(num_context, 3);
  geometry.context_triangles.resize(num_triangles, 3);
  row = 0;
  Eigen::Index triangle = 0;
  for (std::size_t k = 0; k < context.size(); ++k) {
    geometry.context.middleRows(row, context[k].rows()) = context[k];
    geometry.context_triangles.middleRows(triangle, triangles[k].rows()) = triangles[k].array() + static_cast<int>(row);
    row += context[k].rows();
    triangle += triangles[k].rows();
  }
  return geometry;
}

}  // namespace

bool needs_whole_clip(const scene::Scene& scene) {
  const scene::CameraSpec& camera = scene.camera;
  const auto& keys = scene.camera_keys;
  const bool keys_place_camera =
      !keys.empty() && std::all_of(keys.begin(), keys.end(), [](const scene::CameraKey& k) { return k.eye && k.target; });
  const bool framed = !(camera.eye && camera.target) && !keys_place_camera;
  const scene::FieldSpec& field = scene.render.field;
  const bool field_range = field.field != scene::ColorBy::none && field.field != scene::ColorBy::activation &&
                           !field.range;
  const bool plot = scene.render.overlay.enabled && overlay_column(scene) != scene::OverlayPlot::none;
  return framed || !scene.render.ground_height || camera.motion.follow || field_range || plot;
}

MovieLook::MovieLook(const scene::Scene& scene, const FrameAssembly& assembly,
                     const std::vector<model::TrajectorySample>& clip)
    : m_scene(scene), m_assembly(assembly) {
  MYOFEM_PROFILE_SCOPE("render.clip_look");
  const bool whole_clip = needs_whole_clip(scene);
  const std::vector<model::TrajectorySample> none;
  const std::vector<model::TrajectorySample>& samples = whole_clip ? clip : none;
  if (scene.render.field.field != scene::ColorBy::none || scene.render.overlay.enabled)
    m_model.emplace(model::build_model(scene, scene.simulation.duration, model::ModelParts::summary));
  if (scene.render.field.field != scene::ColorBy::none) {
    m_fields.emplace(scene, assembly, *m_model);
    m_fields->fit_range(samples);
  }
  if (scene.render.overlay.enabled) {
    m_overlay.emplace(scene, *m_model);
    m_overlay->set_clip(samples);
  }
  std::vector<Eigen::Vector3d> centres, offsets;
  const FramingGeometry geometry = clip_geometry(scene, assembly, samples, centres, offsets);
  m_view = frame_view(scene, geometry, static_cast<double>(scene.render.width) / scene.render.height);
  m_camera.emplace(scene, m_view, std::move(offsets));
}

FrameLook MovieLook::at(long frame, const model::TrajectorySample& sample) const {
  FrameLook look;
  look.view = m_camera->at(frame, sample.time);
  if (m_overlay) look.overlay = m_overlay->at(sample);
  if (m_fields) m_fields->paint(sample, look);
  return look;
}

}  // namespace myofem::app
