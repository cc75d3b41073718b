#pragma once
/// @file atomic_file.hpp
/// Output files are written whole or not at all: the content goes to a
/// temporary name in the same directory, which is then renamed over the
/// target (rename is atomic within one file system).

#include <functional>
#include <ostream>
#include <string>

namespace myofem {

/// Calls `write` with a stream on a temporary file beside `path`, then renames
/// it to `path`. If `write` throws or the stream fails, the temporary is
/// removed and nothing appears at `path`. Throws InputError naming `path`
/// when the file cannot be written. A symlink stays one: the file it names
/// is replaced. A device, FIFO or socket (/dev/null, /dev/stdout) is written
/// straight through: renaming over it would put a file in its place.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// A name for the file that install_file then puts at `path`: hidden beside
/// the file `path` names (the same file system, for the rename), or in the
/// temporary directory when `path` is a device or FIFO. `suffix` ends it.
std::string temporary_for(const std::string& path, const std::string& suffix);

/// Puts the finished file `temporary` at `path` as write_file_atomically
/// does: renamed over a file, copied into a device or FIFO and then removed.
void install_file(const std::string& temporary, const std::string& path);

/// Throws InputError naming `path` unless a file can be written there: its
/// directory exists and takes new files, and `path` is not a directory.
/// Commands check their outputs before they simulate, so that a long run
/// does not end in "cannot write".
void check_writable(const std::string& path);

}  // namespace myofem
