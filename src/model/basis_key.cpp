#include "model/basis_key.hpp"

#include <stdexcept>

#include "muscle/activation.hpp"
#include "muscle/tendon.hpp"
#include "scene/scene_fingerprint.hpp"
#include "util/errors.hpp"
#include "util/file_hash.hpp"
#include "util/fnv1a.hpp"

namespace myofem::model {

namespace {

/// The schedule as far as [0, window] sees it: its knots before the window's
/// end, then its value there, `value_at(window)` (window 0: the one knot of
/// its value at t = 0).
template <class Value, class ValueAt>
void restrict_schedule(std::vector<double>& times, std::vector<Value>& values, double window, ValueAt value_at) {
  const Value end = value_at(window);
  std::vector<double> kept_times;
  std::vector<Value> kept_values;
  for (std::size_t k = 0; k < times.size() && times[k] < window; ++k) {
    kept_times.push_back(times[k]);
    kept_values.push_back(values[k]);
  }
  kept_times.push_back(window);
  kept_values.push_back(end);
  times = std::move(kept_times);
  values = std::move(kept_values);
}

void restrict_activation_schedule(scene::MuscleSpec& muscle, double window) {
  const muscle::PiecewiseLinear schedule(muscle.activation_times, muscle.activation_values);
  restrict_schedule(muscle.activation_times, muscle.activation_values, window, schedule);
}

/// An anchor motion as muscle::AnchorMotion follows it, one schedule per axis.
void restrict_motion(scene::TendonSpec& tendon, double window) {
  std::vector<double> axis[3];
  for (const Eigen::Vector3d& offset : tendon.motion_offsets)
    for (int d = 0; d < 3; ++d) axis[d].push_back(offset[d]);
  const muscle::AnchorMotion motion{{tendon.motion_times, axis[0]}, {tendon.motion_times, axis[1]},
                                    {tendon.motion_times, axis[2]}};
  restrict_schedule(tendon.motion_times, tendon.motion_offsets, window, motion);
}

void restrict_activation(scene::MuscleSpec& muscle, double window, bool keep_dynamics) {
  if (keep_dynamics && muscle.activation_dynamics) return;  // the dynamics' grid spans the clip: all of it
  restrict_activation_schedule(muscle, window);
  if (!muscle.activation_dynamics) return;
  // a(0) is the excitation's there, whatever the time constants
  muscle.activation_dynamics = false;
  muscle.activation_time = scene::MuscleSpec{}.activation_time;
  muscle.deactivation_time = scene::MuscleSpec{}.deactivation_time;
}

}  // namespace

std::uint64_t basis_key(const scene::Scene& scene) {
  if (!scene.reduction) throw std::logic_error("basis_key: the scene has no [reduction]");
  const scene::ReductionSettings& reduction = *scene.reduction;
  const double window = reduction.training_duration.value_or(0.0);
  const bool training = window > 0.0;

  scene::Scene s = scene;
  bool dynamics_in_window = false;
  if (training) {
    if (s.muscle && s.muscle->activation_dynamics) dynamics_in_window = true;
    for (const auto& m : s.muscles)
      if (m.fibers && m.fibers->activation_dynamics) dynamics_in_window = true;
  }
  s.simulation.duration = dynamics_in_window ? scene.simulation.duration : 0.0;
  s.simulation.integrator = IntegratorOptions{};  // mass_matrix, beside it, stays
  s.render.fps = 0.0;                             // only through cutoff_hz, below
  if (s.muscle) restrict_activation(*s.muscle, window, training);
  for (auto& m : s.muscles)
    if (m.fibers) restrict_activation(*m.fibers, window, training);
  for (auto& tendon : s.tendons) restrict_motion(tendon, window);
  // the cutoff by its value where the build uses it
  if (reduction.modes == 0 || reduction.damp_fast_modes)
    s.reduction->cutoff_hz = reduction.cutoff(scene.render.fps);
  else
    s.reduction->cutoff_hz.reset();

  Fnv1a64 hash;
  hash.add(std::string("myofem basis"));
  hash.add(basis_algorithm_version);
  hash.add(scene::trajectory_fingerprint(s));
  // the surfaces whose vertices meet the colliders (the fingerprint leaves them out)
  for (const scene::ColliderSpec& collider : scene.colliders)
    for (int index : collider.surfaces) {
      const scene::SurfaceSpec& surface = scene.surfaces.at(static_cast<std::size_t>(index));
      add_file_bytes(hash, surface.file);
      hash.add(surface.scale);
      hash.add(surface.tolerance);
      hash.add(surface.muscle);
    }
  return hash.value();
}

}  // namespace myofem::model
