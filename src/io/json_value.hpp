#pragma once
/// @file json_value.hpp
/// A JSON value built in order and written as text: numbers by
/// format_number (12 significant digits; null where not finite, which JSON
/// cannot hold), integers as integers, strings escaped (RFC 8259: quote,
/// backslash and control characters), objects keeping their members in the
/// order added. A container is written on one line, `{"a": 1, "b": [2, 3]}`,
/// or one member per line, indented two spaces per level:
///
///     {
///       "nodes": 56,
///       "colliders": [
///         {"name": "floor"}
///       ]
///     }

#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace myofem::io {

class JsonValue {
 public:
  enum class Layout {
    one_line,             ///< {"a": 1, "b": 2}
    one_member_per_line,  ///< each member on its own line, indented by its depth
  };

  JsonValue(double number);  // NOLINT(google-explicit-constructor): values read as literals
  template <typename Integer, std::enable_if_t<std::is_integral_v<Integer> && !std::is_same_v<Integer, bool>, int> = 0>
  JsonValue(Integer integer) : m_text(std::to_string(integer)) {}  // NOLINT(google-explicit-constructor)
  JsonValue(std::string_view text);                                 // NOLINT(google-explicit-constructor)
  JsonValue(const char* text) : JsonValue(std::string_view(text)) {}  // NOLINT(google-explicit-constructor)
  JsonValue(const std::string& text) : JsonValue(std::string_view(text)) {}  // NOLINT(google-explicit-constructor)

  static JsonValue object(Layout layout = Layout::one_line);
  static JsonValue array(Layout layout = Layout::one_line);

  /// Appends a member to an object (keys are not checked for repeats: the caller's are fixed).
  /// Throws std::logic_error on a value that is not an object.
  JsonValue& add(std::string_view key, JsonValue value);
  /// Appends an element to an array. Throws std::logic_error on a value that is not an array.
  JsonValue& push(JsonValue value);

  /// The value's text (no line break after it).
  std::string text() const;

 private:
  enum class Kind { scalar, object, array };
  JsonValue(Kind kind, Layout layout) : m_kind(kind), m_layout(layout) {}
  void render(std::string& out, int depth) const;

  Kind m_kind = Kind::scalar;
  Layout m_layout = Layout::one_line;
  std::string m_text;  ///< a scalar's JSON text
  std::vector<std::pair<std::string, JsonValue>> m_members;  ///< (quoted key or empty for an element, value)
};

/// `text` as a JSON string literal, quotes included.
std::string json_string(std::string_view text);

}  // namespace myofem::io
