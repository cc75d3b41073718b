#pragma once
// One scene table for a reader's unit test: TOML text parsed as the scene
// file would be, read through a TableReader, and the error a reader throws.

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <string>

#include "fem/box_mesh.hpp"
#include "scene/scene.hpp"
#include "scene/table_reader.hpp"
#include "util/errors.hpp"

namespace myofem::scene::testing {

/// The table of `text` (the keys of one scene table, without its header).
struct Table {
  explicit Table(const std::string& text) : root(toml::parse(text)) {}
  /// A reader as load_scene makes one; `name` as in messages, "[muscle]".
  TableReader reader(const std::string& name) const { return TableReader(root, "scene.toml", name); }
  toml::table root;
};

/// A single-muscle scene of `mesh`, with a [muscle] of F0 `max_isometric_force` (none when 0), as the
/// readers of the tables after [mesh] and [muscle] see it.
inline Scene scene_of(const fem::Mesh& mesh, double max_isometric_force = 0.0) {
  Scene scene;
  scene.mesh = mesh;
  if (max_isometric_force > 0.0) {
    scene.muscle.emplace();
    scene.muscle->max_isometric_force = max_isometric_force;
  }
  return scene;
}

/// Reads `text` with `read(TableReader&)` and then finish(), as load_scene does.
template <class Read>
auto read_whole(const std::string& text, const std::string& name, Read read) {
  const Table table(text);
  TableReader reader = table.reader(name);
  auto value = read(reader);
  reader.finish();
  return value;
}

/// The InputError reading `text` throws (its message and line), or a test failure.
struct Failure {
  std::string message;
  int line = -1;
};
template <class Read>
Failure failure_of(const std::string& text, const std::string& name, Read read) {
  try {
    read_whole(text, name, read);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "scene.toml");
    return {e.what(), e.where().line};
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

/// Whether `failure` is at `line` and says `words`.
inline ::testing::AssertionResult fails_with(const Failure& failure, int line, const std::string& words) {
  if (failure.line == line && failure.message.find(words) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "line " << failure.line << ": " << failure.message << " (expected line "
                                       << line << ", \"" << words << "\")";
}

/// A 1 x 1 x 2 box of two bricks with the generator's sets (ZMIN, ZMAX, EALL, ...).
inline fem::Mesh two_bricks() { return fem::generate_box({1.0, 1.0, 2.0}, {1, 1, 2}, {0.0, 0.0, 0.0}); }

}  // namespace myofem::scene::testing
