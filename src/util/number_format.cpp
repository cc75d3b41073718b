#include "util/number_format.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <stdexcept>

namespace myofem {

namespace {

// %.40g or %.40f of the largest double: 309 digits before the point, 40 after
constexpr std::size_t max_chars = 360;

std::string to_text(double value, std::chars_format format, int precision) {
  if (precision < 0 || precision > 40) throw std::invalid_argument("number format: precision out of 0..40");
  std::array<char, max_chars> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, format, precision);
  if (error != std::errc()) throw std::logic_error("number format: buffer too small");
  return std::string(buffer.data(), end);
}

}  // namespace

std::string format_number(double value, int significant) {
  return to_text(value, std::chars_format::general, std::max(significant, 1));
}

std::string format_fixed(double value, int decimals) { return to_text(value, std::chars_format::fixed, decimals); }

std::string format_hex(std::uint64_t value, int digits) {
  std::array<char, 16> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, 16).ptr;
  std::string text(buffer.data(), end);
  if (text.size() < static_cast<std::size_t>(std::max(digits, 0))) text.insert(0, digits - text.size(), '0');
  return text;
}

std::string align_right(std::string text, std::size_t width) {
  if (text.size() < width) text.insert(0, width - text.size(), ' ');
  return text;
}

std::string align_left(std::string text, std::size_t width) {
  if (text.size() < width) text.append(width - text.size(), ' ');
  return text;
}

}  // namespace myofem
