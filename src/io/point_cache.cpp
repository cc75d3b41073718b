#include "io/point_cache.hpp"

#include <cstdint>
#include <cstring>

#include "util/atomic_file.hpp"
#include "util/errors.hpp"

namespace myofem::io {

namespace {

/// Byte buffer of 32-bit fields in a chosen byte order.
class Fields {
 public:
  explicit Fields(bool big_endian) : m_big(big_endian) {}
  void i32(std::int32_t v) { put(static_cast<std::uint32_t>(v)); }
  void f32(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    put(bits);
  }
  void raw(const char* data, std::size_t size) { m_bytes.append(data, size); }
  const std::string& bytes() const { return m_bytes; }

 private:
  void put(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) m_bytes.push_back(static_cast<char>(v >> (8 * (m_big ? 3 - i : i))));
  }
  bool m_big;
  std::string m_bytes;
};

std::int32_t point_count(const std::string& path, const std::vector<FloatVertices>& frames) {
  if (frames.empty()) throw InputError(path, 0, "no frames to write");
  for (const auto& f : frames)
    if (f.rows() != frames.front().rows()) throw InputError(path, 0, "internal: frames differ in vertex count");
  return static_cast<std::int32_t>(frames.front().rows());
}

void add_positions(Fields& out, const std::vector<FloatVertices>& frames) {
  for (const auto& f : frames)
    for (Eigen::Index i = 0; i < f.rows(); ++i)
      for (int d = 0; d < 3; ++d) out.f32(f(i, d));
}

void write_bytes(const std::string& path, const std::string& bytes) {
  write_file_atomically(path, [&](std::ostream& file) { file.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

}  // namespace

void write_pc2(const std::string& path, const std::vector<FloatVertices>& frames, float start_frame, float sample_rate) {
  const std::int32_t points = point_count(path, frames);
  Fields out(false);
  out.raw("POINTCACHE2\0", 12);
  out.i32(1);
  out.i32(points);
  out.f32(start_frame);
  out.f32(sample_rate);
  out.i32(static_cast<std::int32_t>(frames.size()));
  add_positions(out, frames);
  write_bytes(path, out.bytes());
}

void write_mdd(const std::string& path, const std::vector<FloatVertices>& frames, const std::vector<double>& times) {
  const std::int32_t points = point_count(path, frames);
  if (times.size() != frames.size()) throw InputError(path, 0, "internal: frame and time counts differ");
  Fields out(true);
  out.i32(static_cast<std::int32_t>(frames.size()));
  out.i32(points);
  for (double t : times) out.f32(static_cast<float>(t));
  add_positions(out, frames);
  write_bytes(path, out.bytes());
}

}  // namespace myofem::io
