#include "util/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "util/errors.hpp"

namespace myofem {

namespace {

namespace fs = std::filesystem;

/// Where the content goes: through symlinks to the file they name (the link
/// stays a link).
fs::path resolved(const fs::path& target) {
  std::error_code ec;
  if (!fs::is_symlink(fs::symlink_status(target, ec))) return target;
  const fs::path real = fs::weakly_canonical(target, ec);
  return ec ? target : real;
}

/// A device, FIFO or socket (/dev/null, /dev/stdout on a pipe): there is no
/// file to replace, and renaming over it would put a file in its place.
bool is_stream(const fs::path& target) {
  std::error_code ec;
  const fs::file_status status = fs::status(target, ec);
  return !ec && fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status);
}

void write_stream(const std::string& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, 0, "cannot write file");
  write(out);
  out.flush();
  if (!out) throw InputError(path, 0, "write failed");
}

}  // namespace

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (is_stream(path)) return write_stream(path, write);
  const fs::path target = resolved(path);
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

std::string temporary_for(const std::string& path, const std::string& suffix) {
  const std::string unique = ".tmp" + std::to_string(::getpid()) + suffix;
  if (is_stream(path)) return (fs::temp_directory_path() / ("myofem" + unique)).string();
  const fs::path target = resolved(path);
  return (target.parent_path() / ("." + target.filename().string() + unique)).string();
}

void install_file(const std::string& temporary, const std::string& path) {
  std::error_code ec;
  if (is_stream(path)) {
    std::ifstream in(temporary, std::ios::binary);
    write_stream(path, [&](std::ostream& out) { out << in.rdbuf(); });
    fs::remove(temporary, ec);
    return;
  }
  fs::rename(temporary, resolved(path), ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw InputError(path, 0, "cannot write file: " + ec.message());
  }
}

void check_writable(const std::string& path) {
  const fs::path target(path);
  std::error_code ec;
  if (is_stream(target)) {
    if (::access(path.c_str(), W_OK) != 0) throw InputError(path, 0, "cannot write file: not writable");
    return;
  }
  const fs::path file = resolved(target);
  const fs::path directory = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (fs::is_directory(file, ec)) throw InputError(path, 0, "cannot write file: it is a directory");
  if (!fs::is_directory(directory, ec))
    throw InputError(path, 0, "cannot write file: no directory " + directory.string());
  if (::access(directory.c_str(), W_OK | X_OK) != 0)
    throw InputError(path, 0, "cannot write file: directory " + directory.string() + " is not writable");
}

}  // namespace myofem
