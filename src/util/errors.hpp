#pragma once
/// @file errors.hpp
/// The error tiers of myofem. Input and I/O problems throw InputError, which
/// carries the file (and line, when known) it came from; `main` prints it as
/// `error: <file>[:<line>]: <what>` and exits 2. A simulation that cannot go on
/// throws SolverError; `main` exits 1.

#include <stdexcept>
#include <string>

namespace myofem {

/// Where in an input file something was read; line 0 means "the whole file".
struct SourceLocation {
  std::string file;
  int line = 0;
};

/// Bad input: a missing or malformed file, an unknown key, a value out of range.
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLocation& where, const std::string& what)
      : std::runtime_error(format(where, what)), m_where(where), m_what(what) {}
  InputError(const std::string& file, int line, const std::string& what)
      : InputError(SourceLocation{file, line}, what) {}

  const SourceLocation& where() const { return m_where; }
  /// The message without its location.
  const std::string& reason() const { return m_what; }

 private:
  static std::string format(const SourceLocation& where, const std::string& what) {
    std::string out = where.file;
    if (where.line > 0) out += ":" + std::to_string(where.line);
    return out.empty() ? what : out + ": " + what;
  }
  SourceLocation m_where;
  std::string m_what;
};

/// A computation that cannot continue: a singular matrix, an inverted element,
/// a diverging integration. Carries the simulated time when there is one.
class SolverError : public std::runtime_error {
 public:
  explicit SolverError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace myofem
