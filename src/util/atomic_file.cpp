#include "util/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "util/errors.hpp"

namespace myofem {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temporary =
      target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  try {
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out) throw InputError(path, 0, "cannot write file");
      write(out);
      out.flush();
      if (!out) throw InputError(path, 0, "write failed");
    }
    std::error_code ec;
    fs::rename(temporary, target, ec);
    if (ec) throw InputError(path, 0, "cannot write file: " + ec.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
}

void check_writable(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw InputError(path, 0, "cannot write file: it is a directory");
  if (!fs::is_directory(directory, ec))
    throw InputError(path, 0, "cannot write file: no directory " + directory.string());
  if (::access(directory.c_str(), W_OK | X_OK) != 0)
    throw InputError(path, 0, "cannot write file: directory " + directory.string() + " is not writable");
}

}  // namespace myofem
