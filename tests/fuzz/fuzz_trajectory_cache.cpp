// libFuzzer: the trajectory cache reader (io::read_trajectory_cache). The
// harness writes the FNV-1a checksum the bytes would need (offset 16, over
// offset 24 to the end), so that the fuzzer gets past it to the format; a
// result must be consistent with its header.

#include <cstdint>
#include <cstring>
#include <vector>

#include "fuzz_input.hpp"
#include "io/trajectory_cache.hpp"
#include "util/fnv1a.hpp"

using namespace myofem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  if (bytes.size() >= 24) {
    Fnv1a64 hash;
    hash.add_bytes(bytes.data() + 24, bytes.size() - 24);
    const std::uint64_t sum = hash.value();
    for (int i = 0; i < 8; ++i) bytes[16 + i] = static_cast<std::uint8_t>(sum >> (8 * i));
  }
  const std::string path = fuzz::write_input("clip.cache", bytes.data(), bytes.size());
  fuzz::expect_result_or_input_error([&] {
    const io::TrajectoryCache cache = io::read_trajectory_cache(path);
    const auto& h = cache.header;
    fuzz::require(cache.frames.size() == h.frame_times.size(), "one frame per time");
    for (const auto& frame : cache.frames) {
      const auto dofs = static_cast<Eigen::Index>(3) * h.num_nodes;
      fuzz::require(frame.displacement.size() == dofs && frame.velocity.size() == dofs && frame.force.size() == dofs,
                    "3N values per field");
      fuzz::require(frame.fiber_force.size() == static_cast<Eigen::Index>(h.num_fibers), "one tension per fiber");
    }
  });
  return 0;
}
