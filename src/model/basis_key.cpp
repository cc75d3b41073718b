#include "model/basis_key.hpp"

#include <fstream>
#include <stdexcept>

#include "scene/scene_fingerprint.hpp"
#include "util/errors.hpp"
#include "util/fnv1a.hpp"

namespace myofem::model {

namespace {

/// A piecewise-linear schedule's value at `time` (constant before its first
/// knot and after its last, as muscle::PiecewiseLinear).
template <class Value>
Value value_at(const std::vector<double>& times, const std::vector<Value>& values, double time) {
  if (time <= times.front()) return values.front();
  if (time >= times.back()) return values.back();
  std::size_t hi = 1;
  while (times[hi] <= time) ++hi;
  const double s = (time - times[hi - 1]) / (times[hi] - times[hi - 1]);
  return Value(values[hi - 1] + s * (values[hi] - values[hi - 1]));
}

/// The schedule as far as [0, window] sees it: its knots before the window's
/// end, then its value there (window 0: the one knot of its value at t = 0).
template <class Value>
void restrict_schedule(std::vector<double>& times, std::vector<Value>& values, double window) {
  if (times.empty() || times.size() != values.size()) throw std::logic_error("basis_key: a schedule without knots");
  const Value end = value_at(times, values, window);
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

void restrict_activation(scene::MuscleSpec& muscle, double window, bool keep_dynamics) {
  if (keep_dynamics && muscle.activation_dynamics) return;  // the dynamics' grid spans the clip: all of it
  restrict_schedule(muscle.activation_times, muscle.activation_values, window);
  if (!muscle.activation_dynamics) return;
  // a(0) is the excitation's there, whatever the time constants
  muscle.activation_dynamics = false;
  muscle.activation_time = scene::MuscleSpec{}.activation_time;
  muscle.deactivation_time = scene::MuscleSpec{}.deactivation_time;
}

void add_file(Fnv1a64& hash, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read the file");
  char buffer[1 << 16];
  std::uint64_t size = 0;
  while (in) {
    in.read(buffer, sizeof buffer);
    const std::streamsize got = in.gcount();
    hash.add_bytes(buffer, static_cast<std::size_t>(got));
    size += static_cast<std::uint64_t>(got);
  }
  hash.add(size);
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
  for (auto& tendon : s.tendons) restrict_schedule(tendon.motion_times, tendon.motion_offsets, window);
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
      add_file(hash, surface.file);
      hash.add(surface.scale);
      hash.add(surface.tolerance);
      hash.add(surface.muscle);
    }
  return hash.value();
}

}  // namespace myofem::model
