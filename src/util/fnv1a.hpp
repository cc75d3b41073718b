#pragma once
/// @file fnv1a.hpp
/// FNV-1a, 64 bits (offset basis 0xcbf29ce484222325, prime 0x100000001b3):
/// the checksum of trajectory caches and the fingerprint of scenes. Simple
/// enough to recompute in a few lines of any language; not cryptographic.

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace myofem {

class Fnv1a64 {
 public:
  void add_bytes(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      m_hash ^= bytes[i];
      m_hash *= 0x100000001b3ULL;
    }
  }
  /// A number as its 8 little-endian bytes (ints widened to int64, reals as
  /// IEEE doubles), so the value and not the C++ type decides the hash.
  template <class T>
  void add(T value) {
    static_assert(std::is_arithmetic_v<T>);
    std::uint64_t bits;
    if constexpr (std::is_floating_point_v<T>) {
      const double d = static_cast<double>(value);
      std::memcpy(&bits, &d, 8);
    } else {
      bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(value));
    }
    unsigned char le[8];
    for (int i = 0; i < 8; ++i) le[i] = static_cast<unsigned char>(bits >> (8 * i));
    add_bytes(le, 8);
  }
  /// A string as its length, then its bytes (so "ab","c" differs from "a","bc").
  void add(const std::string& text) {
    add(text.size());
    add_bytes(text.data(), text.size());
  }
  std::uint64_t value() const { return m_hash; }

 private:
  std::uint64_t m_hash = 0xcbf29ce484222325ULL;
};

}  // namespace myofem
