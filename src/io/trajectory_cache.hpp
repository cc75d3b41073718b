#pragma once
/// @file trajectory_cache.hpp
/// The trajectory cache: every frame's state of a simulated clip, written by
/// `myofem simulate --cache F`, read by `render --from-cache` and `export`.
///
/// Format, version 2. Little-endian throughout; u32/u64 unsigned integers,
/// f64 IEEE-754 binary64. N nodes, F fibers, K frames, J joint values per
/// frame (2 with a dynamic [joint], whose angle is a state; 0 otherwise).
/// Version 2 added J (offset 76, reserved in version 1) and the joint values.
///
///     offset  size  field
///      0       8    magic "MYOFEMTC" (ASCII, no terminator)
///      8       4    u32 version = 2
///     12       4    u32 reserved = 0
///     16       8    u64 checksum: FNV-1a-64 of every byte from offset 24 to
///                   the end of the file (header rest, frame times, payload)
///     24       8    u64 file size in bytes = 80 + 8 K + K * 8 (1 + 9 N + F + J)
///     32       8    u64 scene fingerprint (scene/scene_fingerprint.hpp): mesh,
///                   material, loads, muscle, tendons, joint, integrator, fps,
///                   duration
///     40       8    f64 fps ([render] fps)
///     48       8    f64 duration, s ([simulation] duration)
///     56       4    u32 node count N
///     60       4    u32 dof count = 3 N
///     64       4    u32 free dof count (3 N less the fixed DOFs)
///     68       4    u32 fiber count F
///     72       4    u32 frame count K
///     76       4    u32 joint values per frame J (0 or 2)
///     80      8K    f64 frame times, s
///     80+8K         K frame records of 8 (1 + 9 N + F + J) bytes each:
///                     f64 activation
///                     f64 displacement[3N]  (node-major x, y, z; cm)
///                     f64 velocity[3N]      (cm/s)
///                     f64 force[3N]         applied nodal forces: gravity,
///                                           loads, fibers, tendons (dyne)
///                     f64 fiber_force[F]    fiber tensions (dyne)
///                     f64 joint_angle       J = 2 only: the dynamic joint's
///                                           angle (rad) ...
///                     f64 joint_rate        ... and its rate (rad/s)
///
/// FNV-1a-64: h = 0xcbf29ce484222325; for each byte b: h ^= b, h *= 0x100000001b3 (mod 2^64).
/// Nodes are the mesh's rows (input order); fibers are the model's (muscle::make_edge_fibers).
/// A kinematic joint stores nothing (J = 0): its angle follows from the displacement.

#include <cstdint>
#include <string>
#include <vector>

#include "model/trajectory_sample.hpp"

namespace myofem::io {

inline constexpr std::uint32_t trajectory_cache_version = 2;

/// What identifies the clip a cache holds.
struct TrajectoryCacheHeader {
  std::uint64_t fingerprint = 0;
  double fps = 0.0;
  double duration = 0.0;
  std::uint32_t num_nodes = 0;
  std::uint32_t num_free_dofs = 0;
  std::uint32_t num_fibers = 0;
  bool has_joint = false;  ///< frames carry joint_angle and joint_rate (J = 2)
  std::vector<double> frame_times;
};

struct TrajectoryCache {
  TrajectoryCacheHeader header;
  std::vector<model::TrajectorySample> frames;  ///< frames[k].time = header.frame_times[k]
};

/// Writes the cache atomically (whole or not at all). Every sample must have
/// 3 N displacement, velocity and force values and F fiber forces (and, with
/// has_joint, its joint_angle and joint_rate).
void write_trajectory_cache(const std::string& path, const TrajectoryCache& cache);

/// Reads and verifies a cache: magic, version, size, checksum and the sizes
/// agreeing with each other. Throws InputError(path, 0, what) otherwise, so a
/// truncated or corrupted file is never used.
TrajectoryCache read_trajectory_cache(const std::string& path);

}  // namespace myofem::io
