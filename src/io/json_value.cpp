#include "io/json_value.hpp"

#include <cmath>
#include <stdexcept>

#include "util/number_format.hpp"

namespace myofem::io {

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += "\\u00";
          out += "0123456789abcdef"[(c >> 4) & 0xf];
          out += "0123456789abcdef"[c & 0xf];
        } else {
          out += c;  // UTF-8 passes through: JSON text is UTF-8
        }
    }
  }
  return out + "\"";
}

JsonValue::JsonValue(double number) : m_text(std::isfinite(number) ? format_number(number) : "null") {}

JsonValue::JsonValue(std::string_view text) : m_text(json_string(text)) {}

JsonValue JsonValue::object(Layout layout) { return JsonValue(Kind::object, layout); }

JsonValue JsonValue::array(Layout layout) { return JsonValue(Kind::array, layout); }

JsonValue& JsonValue::add(std::string_view key, JsonValue value) {
  if (m_kind != Kind::object) throw std::logic_error("JsonValue::add on a value that is not an object");
  m_members.emplace_back(json_string(key), std::move(value));
  return *this;
}

JsonValue& JsonValue::push(JsonValue value) {
  if (m_kind != Kind::array) throw std::logic_error("JsonValue::push on a value that is not an array");
  m_members.emplace_back(std::string(), std::move(value));
  return *this;
}

std::string JsonValue::text() const {
  std::string out;
  render(out, 0);
  return out;
}

void JsonValue::render(std::string& out, int depth) const {
  if (m_kind == Kind::scalar) {
    out += m_text;
    return;
  }
  const bool object = m_kind == Kind::object;
  out += object ? '{' : '[';
  const bool lines = m_layout == Layout::one_member_per_line && !m_members.empty();
  for (std::size_t i = 0; i < m_members.size(); ++i) {
    if (i > 0) out += lines ? "," : ", ";
    if (lines) out += '\n' + std::string(2 * static_cast<std::size_t>(depth + 1), ' ');
    if (object) out += m_members[i].first + ": ";
    m_members[i].second.render(out, depth + 1);
  }
  if (lines) out += '\n' + std::string(2 * static_cast<std::size_t>(depth), ' ');
  out += object ? '}' : ']';
}

}  // namespace myofem::io
