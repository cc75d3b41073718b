#pragma once
/// @file cage_cache.hpp
/// A scene's [mesh] generator = "cage" builds its cage as the scene loads,
/// and keeps it beside the scene as a deck whose first line carries a key:
/// a hash of the surface's bytes, its unit, the brick counts, the bones'
/// bytes and distances, and the cage algorithm's version. A later load whose
/// key matches reads the deck instead of caging again; any change to the
/// surface or the options makes a new key, and the deck is rebuilt.

#include <cstdint>
#include <string>
#include <vector>

#include "cage/cage_job.hpp"
#include "fem/mesh.hpp"

namespace myofem::cage {

/// Bumped whenever a change to the caging would give a different cage for
/// the same input, so that old caches are rebuilt.
inline constexpr int cage_algorithm_version = 1;

/// The job's key (FNV-1a-64).
/// @throws InputError when the surface or a bone file cannot be read
std::uint64_t cage_key(const CageJob& job);

/// The first line of a cached deck with this key.
std::string cache_key_line(std::uint64_t key);

struct CachedCage {
  fem::Mesh mesh;
  bool rebuilt = false;               ///< caged now (no matching cache)
  std::vector<std::string> warnings;  ///< the caging's, and a cache that could not be written
};

/// The cage of `job`: read from `cache_path` when its key matches, else
/// built and written there (atomically; a cache that cannot be written is a
/// warning, not an error).
CachedCage cached_cage(const CageJob& job, const std::string& cache_path);

}  // namespace myofem::cage
