#include "util/input_file.hpp"

#include <filesystem>

namespace myofem {

std::string not_a_regular_file(const std::string& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);  // follows links
  if (error || status.type() == std::filesystem::file_type::not_found) return "";
  if (status.type() == std::filesystem::file_type::directory) return "is a directory";
  if (status.type() != std::filesystem::file_type::regular) return "is a device, a pipe or a socket, not a file";
  return "";
}

}  // namespace myofem
