#pragma once
/// @file cache_match.hpp
/// Ties a trajectory cache to the scene it is used with: the header a scene's
/// clip implies, and loading a cache only when it matches it.

#include <string>

#include "io/trajectory_cache.hpp"
#include "scene/scene.hpp"

namespace myofem::app {

/// The header of `scene`'s clip (fibers: the model's count, which the
/// fingerprint already pins down through the mesh and [muscle]).
io::TrajectoryCacheHeader clip_cache_header(const scene::Scene& scene, int num_fibers);

/// Reads the cache at `path` (verifying it) and checks it was made from this
/// scene: fingerprint, nodes, DOFs, fps, duration and every frame time.
/// Throws InputError(path, 0, what) naming the first difference.
io::TrajectoryCache load_matching_cache(const std::string& path, const scene::Scene& scene);

}  // namespace myofem::app
