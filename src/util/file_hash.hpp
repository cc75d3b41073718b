#pragma once
/// @file file_hash.hpp
/// A file's bytes into a running FNV-1a-64 hash (util/fnv1a.hpp), for the
/// keys of what is kept beside a scene (the cage, the reduced basis).

#include <string>

#include "util/fnv1a.hpp"

namespace myofem {

/// Adds every byte of the file at `path`, then its size.
/// @throws InputError(path, 0, ...) when it cannot be read
void add_file_bytes(Fnv1a64& hash, const std::string& path);

}  // namespace myofem
