#pragma once
/// @file scene_fingerprint.hpp
/// A 64-bit fingerprint of everything in a scene that decides its simulated
/// trajectory at the clip's frame times: the mesh (nodes, connectivity), the
/// material, gravity, fixed sets, nodal loads, damping, the muscle and its
/// activation, the tendons, the [joint] (its hinge, limits, coupling and, when
/// dynamic, its body and tendons), the integrator settings, fps and duration. Not
/// the surfaces, camera, lights or the rest of [render]: a trajectory cache
/// stays valid when only the look of the frames changes.

#include <cstdint>

#include "scene/scene.hpp"

namespace myofem::scene {

/// FNV-1a-64 over those values (util/fnv1a.hpp), in a fixed order.
std::uint64_t trajectory_fingerprint(const Scene& scene);

}  // namespace myofem::scene
