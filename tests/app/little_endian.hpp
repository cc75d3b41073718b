#pragma once
/// @file little_endian.hpp
/// Reads a value stored little-endian in a byte string (the trajectory cache
/// and the point caches), independently of the writers under test.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace myofem::testing {

template <class T>
T little_endian(const std::string& bytes, std::size_t at) {
  std::uint64_t bits = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) bits |= std::uint64_t(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  T value;
  std::memcpy(&value, &bits, sizeof(T));
  return value;
}

}  // namespace myofem::testing
