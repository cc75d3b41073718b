#pragma once
// The fuzzer's bytes as a file of the reader's kind, in a folder of this
// process (the readers take paths), and the harnesses' verdict on what a
// reader did with it.

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "util/errors.hpp"

namespace myofem::fuzz {

/// A scratch folder for this process, made once.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::filesystem::path d = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / ("myofem_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes the bytes to scratch_dir()/name and returns its path.
inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (scratch_dir() / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  return path;
}

/// Runs read(): a result (checked by the caller inside read) or an
/// InputError are what bad input may give; anything else aborts, which the
/// fuzzer records as a crash with its input.
template <class Read>
void expect_result_or_input_error(Read read) {
  try {
    read();
  } catch (const InputError&) {
    // the clear `error: <file>[:<line>]: <what>`
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: not an InputError: %s\n", e.what());
    std::abort();
  }
}

/// A check on a valid result.
inline void require(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz: invalid result: %s\n", what);
  std::abort();
}

}  // namespace myofem::fuzz
