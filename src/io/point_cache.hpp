#pragma once
/// @file point_cache.hpp
/// Vertex animation as point caches, the per-frame vertex positions that
/// Blender's Mesh Cache modifier (and Maya, Houdini, 3ds Max) play on a mesh
/// with the same vertices in the same order.
///
/// PC2, little-endian:
///     char[12] "POINTCACHE2\0", i32 version = 1, i32 point count P,
///     f32 start frame, f32 sample rate (frames between samples),
///     i32 sample count S, then S x P x (f32 x, y, z).
/// MDD (LightWave), big-endian:
///     i32 frame count S, i32 point count P, f32 time[S] (s),
///     then S x P x (f32 x, y, z).

#include <string>
#include <vector>

#include "io/obj_writer.hpp"

namespace myofem::io {

/// frames[k]: the P vertex positions of sample k (all the same P). Atomic.
void write_pc2(const std::string& path, const std::vector<FloatVertices>& frames, float start_frame, float sample_rate);

/// frames[k] at times[k], s. Atomic.
void write_mdd(const std::string& path, const std::vector<FloatVertices>& frames, const std::vector<double>& times);

}  // namespace myofem::io
