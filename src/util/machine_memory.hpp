#pragma once
/// @file machine_memory.hpp
/// How much memory this process may use: the machine's physical memory,
/// less where a control group or an address-space limit (ulimit -v) allows
/// less. A model or a frame that needs more is refused up front, with the
/// two numbers, rather than dying in an allocation or under the kernel's
/// out-of-memory killer.

#include <cstdint>
#include <string>

namespace myofem {

/// Bytes: min(physical memory, cgroup v2 memory.max or v1 limit, RLIMIT_AS).
std::uint64_t usable_memory_bytes();

/// "3.2 GB", "850 MB".
std::string format_bytes(double bytes);

}  // namespace myofem
