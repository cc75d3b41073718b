#pragma once
/// @file table_reader.hpp
/// Typed, located access to one TOML table of a scene. Every key read is
/// marked used; finish() rejects whatever is left, so a misspelt key never
/// passes silently. Errors name the scene file and the line.

#include <Eigen/Core>
#include <toml++/toml.h>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "util/choices.hpp"
#include "util/errors.hpp"

namespace myofem::scene {

class TableReader {
 public:
  /// @param[in] table the table (not owned; must outlive the reader)
  /// @param[in] file the scene file, for messages
  /// @param[in] name the table's name as written in the scene, e.g. "[material]"
  TableReader(const toml::table& table, std::string file, std::string name);

  bool has(const std::string& key) const;
  /// Whether `key` is present and an array (not marked used).
  bool is_array(const std::string& key) const;
  /// Whether `key` is present and true or false (not marked used).
  bool is_boolean(const std::string& key) const;

  double required_number(const std::string& key);
  double number(const std::string& key, double fallback);
  /// A number that must be > 0.
  double positive_number(const std::string& key);
  double positive_number(const std::string& key, double fallback);
  long integer(const std::string& key, long fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string required_string(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  Eigen::Vector3d required_vector3(const std::string& key);
  Eigen::Vector3d vector3(const std::string& key, const Eigen::Vector3d& fallback);
  /// A display colour: three numbers in [0, 1] (a 0-255 colour is refused,
  /// not drawn white).
  Eigen::Vector3d color(const std::string& key, const Eigen::Vector3d& fallback);
  /// One of an enum's words (util/choices.hpp): `fallback` when absent; a
  /// word not among them fails with "must be \"a\", \"b\" or \"c\"".
  template <class Enum>
  Enum choice(const std::string& key, Enum fallback) {
    const auto choices = choices_of(fallback);
    const std::string word = string(key, std::string(choices.name(fallback)));
    if (const auto value = choices.parse(word)) return *value;
    fail(key, "must be " + choices.listing());
  }
  /// An array of numbers of any length (>= 1).
  std::vector<double> number_array(const std::string& key);
  /// [[t, v1, v2, ...], ...] knots with increasing t and `width` values
  /// each (an activation or motion schedule).
  std::vector<std::vector<double>> knots(const std::string& key, std::size_t width);
  /// An array of strings; otherwise fails with `what` ("must be an array of ...").
  std::vector<std::string> string_array(const std::string& key, const std::string& what);
  /// A file named by a string, relative to `scene_dir` unless absolute;
  /// fails "<kind> '<path>' does not exist" when it does not.
  std::filesystem::path existing_file(const std::string& key, const std::filesystem::path& scene_dir,
                                      const std::string& kind);
  /// A sub-table, marked used.
  const toml::table* subtable(const std::string& key);
  /// An array of tables ([[name]]), marked used; empty when absent.
  std::vector<const toml::table*> table_array(const std::string& key);

  /// The whole table as toml++ prints it (keys sorted, so stable): what a
  /// fingerprint of everything the table says hashes.
  std::string text() const;

  /// Throws for the first key that was never read.
  void finish() const;

  /// An error at the line of `key` (or of the table when the key is absent).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  /// The line of `key`, or of the table.
  int line_of(const std::string& key) const;
  const std::string& file() const { return m_file; }

 private:
  const toml::node* get(const std::string& key);
  Eigen::Vector3d parse_vector3(const std::string& key, const toml::node& node) const;

  const toml::table& m_table;
  std::string m_file;
  std::string m_name;
  std::set<std::string> m_used;
};

}  // namespace myofem::scene
