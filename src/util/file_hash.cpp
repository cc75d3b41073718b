#include "util/file_hash.hpp"

#include <cstdint>
#include <fstream>

#include "util/errors.hpp"

namespace myofem {

void add_file_bytes(Fnv1a64& hash, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read the file");
  char buffer[1 << 16];
  std::uint64_t size = 0;
  while (in) {
    in.read(buffer, sizeof buffer);
    const std::streamsize got = in.gcount();
    hash.add_bytes(buffer, static_cast<std::size_t>(got));
    size += static_cast<std::uint64_t>(got);
  }
  hash.add(size);
}

}  // namespace myofem
