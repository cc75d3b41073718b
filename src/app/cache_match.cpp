#include "app/cache_match.hpp"

#include "model/frame_clip.hpp"
#include "scene/scene_fingerprint.hpp"
#include "util/errors.hpp"
#include "util/number_format.hpp"

namespace myofem::app {

namespace {

std::string number(double value) { return format_number(value, round_trip_digits); }

}  // namespace

io::TrajectoryCacheHeader clip_cache_header(const scene::Scene& scene, int num_fibers) {
  io::TrajectoryCacheHeader h;
  h.fingerprint = scene::trajectory_fingerprint(scene);
  h.fps = scene.render.fps;
  h.duration = scene.simulation.duration;
  h.num_nodes = static_cast<std::uint32_t>(scene.mesh.num_nodes());
  h.num_free_dofs = static_cast<std::uint32_t>(scene.mesh.num_dofs() - static_cast<int>(scene.fixed_dofs().size()));
  h.num_fibers = static_cast<std::uint32_t>(num_fibers);
  h.has_joint = scene.joint && scene.joint->coupling == scene::Coupling::dynamic;  // a kinematic angle follows from the displacement
  h.frame_times = model::frame_clip(scene).times;
  return h;
}

io::TrajectoryCache load_matching_cache(const std::string& path, const scene::Scene& scene) {
  io::TrajectoryCache cache = io::read_trajectory_cache(path);
  const auto& got = cache.header;
  const io::TrajectoryCacheHeader want = clip_cache_header(scene, 0);
  auto refuse = [&](const std::string& what) {
    throw InputError(path, 0, "does not match " + scene.file + ": " + what + " (re-run myofem simulate --cache)");
  };
  if (got.num_nodes != want.num_nodes)
    refuse("the cache has " + std::to_string(got.num_nodes) + " nodes, the mesh " + std::to_string(want.num_nodes));
  if (got.num_free_dofs != want.num_free_dofs)
    refuse("the cache has " + std::to_string(got.num_free_dofs) + " free DOFs, the scene " + std::to_string(want.num_free_dofs));
  if (got.has_joint != want.has_joint)
    refuse(want.has_joint ? "the cache stores no joint angle, the scene's [joint] is dynamic"
                          : "the cache stores a joint angle, the scene has no dynamic [joint]");
  if (got.fps != want.fps) refuse("the cache is at " + number(got.fps) + " fps, the scene at " + number(want.fps));
  if (got.duration != want.duration)
    refuse("the cache lasts " + number(got.duration) + " s, the scene " + number(want.duration) + " s");
  if (got.frame_times.size() != want.frame_times.size())
    refuse("the cache has " + std::to_string(got.frame_times.size()) + " frames, the clip " +
           std::to_string(want.frame_times.size()));
  for (std::size_t k = 0; k < got.frame_times.size(); ++k)
    if (got.frame_times[k] != want.frame_times[k])
      refuse("frame " + std::to_string(k) + " is at " + number(got.frame_times[k]) + " s in the cache, " +
             number(want.frame_times[k]) + " s in the clip");
  if (got.fingerprint != want.fingerprint)
    refuse("scene fingerprint " + format_hex(got.fingerprint) + " in the cache, " + format_hex(want.fingerprint) +
           " for the scene (its mesh, material, loads, muscle, tendons, joint, colliders or integrator settings differ "
           "from those the cache was simulated with, or a myofem that fingerprinted fewer of them wrote it)");
  return cache;
}

}  // namespace myofem::app
