#pragma once
/// @file shell_quote.hpp
/// Quoting for the commands run through std::system (the plotting script,
/// ffmpeg): any path, quotes and spaces included, reaches them as one word.

#include <string>

namespace myofem {

/// `text` as one POSIX shell word: in single quotes, each ' as '\''.
inline std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace myofem
