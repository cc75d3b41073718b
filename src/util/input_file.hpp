#pragma once
/// @file input_file.hpp
/// What an input path must be before it is read whole: a regular file (or
/// a link to one). A device (/dev/zero, /dev/urandom), a FIFO with no writer
/// or a socket would make a reader hang or read without end.

#include <string>

namespace myofem {

/// Why `path` cannot be read as an input file: "is a directory", "is a
/// device, a pipe or a socket, not a file"; empty when it is a regular file
/// or does not exist (opening it then says so).
std::string not_a_regular_file(const std::string& path);

}  // namespace myofem
