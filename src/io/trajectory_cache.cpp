#include "io/trajectory_cache.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "util/atomic_file.hpp"
#include "util/errors.hpp"
#include "util/fnv1a.hpp"
#include "util/little_endian.hpp"
#include "util/machine_memory.hpp"

namespace myofem::io {

namespace {

constexpr char magic[8] = {'M', 'Y', 'O', 'F', 'E', 'M', 'T', 'C'};
constexpr std::size_t header_size = 80;
constexpr std::size_t checksum_offset = 16;
constexpr std::size_t checksummed_from = 24;

constexpr std::uint32_t joint_values = 2;  // angle, rate

std::uint32_t joint_count(bool has_joint) { return has_joint ? joint_values : 0; }

std::uint64_t record_bytes(std::uint64_t nodes, std::uint64_t fibers, std::uint64_t joint) {
  return 8 * (1 + 9 * nodes + fibers + joint);
}

/// The file size the counts imply; 0 when it would not fit in 64 bits.
std::uint64_t expected_size(std::uint64_t nodes, std::uint64_t fibers, std::uint64_t joint, std::uint64_t frames) {
  const std::uint64_t fixed = header_size + 8 * frames, record = record_bytes(nodes, fibers, joint);
  if (frames != 0 && record > (std::numeric_limits<std::uint64_t>::max() - fixed) / frames) return 0;
  return fixed + frames * record;
}

std::uint64_t checksum(const std::string& bytes) {
  Fnv1a64 hash;
  hash.add_bytes(bytes.data() + checksummed_from, bytes.size() - checksummed_from);
  return hash.value();
}

void check_sample(const model::TrajectorySample& s, const TrajectoryCacheHeader& h, const std::string& path) {
  const Eigen::Index dofs = 3 * static_cast<Eigen::Index>(h.num_nodes);
  if (s.displacement.size() != dofs || s.velocity.size() != dofs || s.force.size() != dofs ||
      s.fiber_force.size() != static_cast<Eigen::Index>(h.num_fibers))
    throw InputError(path, 0, "internal: a trajectory sample does not match the cache's sizes");
}

}  // namespace

void write_trajectory_cache(const std::string& path, const TrajectoryCache& cache) {
  const auto& h = cache.header;
  if (cache.frames.size() != h.frame_times.size())
    throw InputError(path, 0, "internal: frame count and frame times disagree");
  const std::uint64_t size = expected_size(h.num_nodes, h.num_fibers, joint_count(h.has_joint), h.frame_times.size());
  std::string bytes;
  bytes.reserve(size);
  Encoder out(bytes);
  bytes.append(magic, sizeof magic);
  out.u32(trajectory_cache_version);
  out.u32(0);
  out.u64(0);  // checksum, filled in below
  out.u64(size);
  out.u64(h.fingerprint);
  out.f64(h.fps);
  out.f64(h.duration);
  out.u32(h.num_nodes);
  out.u32(3 * h.num_nodes);
  out.u32(h.num_free_dofs);
  out.u32(h.num_fibers);
  out.u32(static_cast<std::uint32_t>(h.frame_times.size()));
  out.u32(joint_count(h.has_joint));
  for (double t : h.frame_times) out.f64(t);
  for (const auto& s : cache.frames) {
    check_sample(s, h, path);
    out.f64(s.activation);
    for (const Eigen::VectorXd* v : {&s.displacement, &s.velocity, &s.force})
      for (Eigen::Index i = 0; i < v->size(); ++i) out.f64((*v)[i]);
    for (Eigen::Index i = 0; i < s.fiber_force.size(); ++i) out.f64(s.fiber_force[i]);
    if (h.has_joint) {
      out.f64(s.joint_angle);
      out.f64(s.joint_rate);
    }
  }
  std::string sum;
  Encoder(sum).u64(checksum(bytes));
  bytes.replace(checksum_offset, 8, sum);
  write_file_atomically(path, [&](std::ostream& file) { file.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

TrajectoryCache read_trajectory_cache(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, 0, "cannot open the trajectory cache");
  // the header first, then as many bytes as it says: a device or a pipe is
  // read no further than that (/dev/zero would have no end), and the file
  // is read once, so a cache cut short while it is read reads as truncated
  std::string bytes(header_size, '\0');
  file.read(bytes.data(), static_cast<std::streamsize>(header_size));
  bytes.resize(static_cast<std::size_t>(file.gcount()));
  if (file.bad()) throw InputError(path, 0, "cannot read the trajectory cache");
  if (bytes.size() < header_size || std::memcmp(bytes.data(), magic, sizeof magic) != 0) {
    if (bytes.size() >= sizeof magic && std::memcmp(bytes.data(), magic, sizeof magic) == 0)
      throw InputError(path, 0, "truncated trajectory cache: " + std::to_string(bytes.size()) + " bytes, shorter than its header");
    throw InputError(path, 0, "not a myofem trajectory cache (no MYOFEMTC magic)");
  }
  Decoder in(bytes, sizeof magic);
  const std::uint32_t version = in.u32();
  if (version != trajectory_cache_version)
    throw InputError(path, 0, "trajectory cache format version " + std::to_string(version) + "; this myofem reads version " +
                                  std::to_string(trajectory_cache_version) + " (re-run myofem simulate --cache)");
  const std::uint32_t reserved = in.u32();
  const std::uint64_t stored_checksum = in.u64();
  const std::uint64_t stated_size = in.u64();
  if (stated_size < header_size)
    throw InputError(path, 0, "damaged trajectory cache: its header says " + std::to_string(stated_size) + " bytes");
  if (stated_size > usable_memory_bytes())
    throw InputError(path, 0, "the trajectory cache says it holds " + format_bytes(static_cast<double>(stated_size)) +
                                  ", more than this machine allows (" +
                                  format_bytes(static_cast<double>(usable_memory_bytes())) + ")");
  // in pieces, so that a header claiming more than there is costs no more
  // memory than what is there
  constexpr std::size_t piece = 1 << 20;
  while (bytes.size() < stated_size && file) {
    const std::size_t at = bytes.size();
    bytes.resize(at + static_cast<std::size_t>(std::min<std::uint64_t>(piece, stated_size - at)));
    file.read(bytes.data() + at, static_cast<std::streamsize>(bytes.size() - at));
    bytes.resize(at + static_cast<std::size_t>(file.gcount()));
  }
  const std::uint64_t read = bytes.size();
  if (file.bad()) throw InputError(path, 0, "cannot read the trajectory cache");
  const bool longer = read == stated_size && file.peek() != std::ifstream::traits_type::eof();
  if (read != stated_size || longer)
    throw InputError(path, 0, "truncated or damaged trajectory cache: " +
                                  (longer ? std::string("more") : std::to_string(read)) + " bytes, its header says " +
                                  std::to_string(stated_size));
  if (checksum(bytes) != stored_checksum || reserved != 0)
    throw InputError(path, 0, "corrupted trajectory cache: the checksum does not match its contents");

  TrajectoryCache cache;
  auto& h = cache.header;
  h.fingerprint = in.u64();
  h.fps = in.f64();
  h.duration = in.f64();
  h.num_nodes = in.u32();
  const std::uint32_t dofs = in.u32();
  h.num_free_dofs = in.u32();
  h.num_fibers = in.u32();
  const std::uint32_t frames = in.u32();
  const std::uint32_t joint = in.u32();
  h.has_joint = joint == joint_values;
  // a file with a valid checksum but inconsistent counts was written wrongly: refuse it too
  if (dofs != 3ull * h.num_nodes || h.num_free_dofs > dofs || (joint != 0 && joint != joint_values) ||
      expected_size(h.num_nodes, h.num_fibers, joint, frames) != bytes.size())
    throw InputError(path, 0, "inconsistent trajectory cache: its counts do not add up to its size");
  h.frame_times.resize(frames);
  for (auto& t : h.frame_times) t = in.f64();
  cache.frames.resize(frames);
  for (std::uint32_t k = 0; k < frames; ++k) {
    auto& s = cache.frames[k];
    s.time = h.frame_times[k];
    s.activation = in.f64();
    for (Eigen::VectorXd* v : {&s.displacement, &s.velocity, &s.force}) {
      v->resize(dofs);
      for (std::uint32_t i = 0; i < dofs; ++i) (*v)[i] = in.f64();
    }
    s.fiber_force.resize(h.num_fibers);
    for (std::uint32_t i = 0; i < h.num_fibers; ++i) s.fiber_force[i] = in.f64();
    if (h.has_joint) {
      s.joint_angle = in.f64();
      s.joint_rate = in.f64();
    }
  }
  return cache;
}

}  // namespace myofem::io
