#pragma once
/// @file little_endian.hpp
/// Little-endian fields in a byte buffer: u32, u64 unsigned integers and f64
/// IEEE-754 binary64 stored bit for bit (a double read back is the double
/// written). For the binary files myofem keeps (trajectory caches, kept
/// reduced bases).

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace myofem {

/// Appends little-endian fields to a byte buffer.
class Encoder {
 public:
  explicit Encoder(std::string& out) : m_out(out) {}
  void u32(std::uint32_t v) { put(v, 4); }
  void u64(std::uint64_t v) { put(v, 8); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, 8);
    put(bits, 8);
  }

 private:
  void put(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) m_out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  std::string& m_out;
};

/// Reads little-endian fields from a buffer. A read past its end throws
/// std::out_of_range (a file whose counts claim more than it holds).
class Decoder {
 public:
  Decoder(const std::string& in, std::size_t offset) : m_in(in), m_at(offset) {}
  std::uint32_t u32() { return static_cast<std::uint32_t>(get(4)); }
  std::uint64_t u64() { return get(8); }
  double f64() {
    const std::uint64_t bits = get(8);
    double v;
    std::memcpy(&v, &bits, 8);
    return v;
  }
  /// Passes over `bytes` bytes (a string's, read from the buffer by offset()).
  void skip(std::size_t bytes) {
    if (m_at > m_in.size() || m_in.size() - m_at < bytes) throw std::out_of_range("read past the end of the buffer");
    m_at += bytes;
  }
  std::size_t offset() const { return m_at; }
  std::size_t remaining() const { return m_in.size() - m_at; }

 private:
  std::uint64_t get(int bytes) {
    if (m_at > m_in.size() || m_in.size() - m_at < static_cast<std::size_t>(bytes))
      throw std::out_of_range("read past the end of the buffer");
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(m_in[m_at + i])) << (8 * i);
    m_at += bytes;
    return v;
  }
  const std::string& m_in;
  std::size_t m_at;
};

}  // namespace myofem
