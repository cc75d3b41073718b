#include "fem/inp_syntax.hpp"

#include <cctype>

namespace myofem::fem::inp {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string_view trim(std::string_view s) {
  std::size_t begin = 0;
  std::size_t end = s.size();
  while (begin < end && is_space(s[begin])) ++begin;
  while (end > begin && is_space(s[end - 1])) --end;
  return s.substr(begin, end - begin);
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

void split_commas(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      tokens.push_back(trim(line.substr(start)));
      return;
    }
    tokens.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

std::string quote_token(std::string_view token) {
  constexpr std::size_t max_shown = 40;
  if (token.size() > max_shown) return "'" + std::string(token.substr(0, max_shown)) + "...'";
  return "'" + std::string(token) + "'";
}

std::string unquote(std::string_view value) {
  if (value.size() >= 2 && value.front() == '"' && value.back() == '"') value = value.substr(1, value.size() - 2);
  return std::string(value);
}

Keyword parse_keyword(std::string_view text) {
  std::vector<std::string_view> parts;
  split_commas(text, parts);
  Keyword kw;
  for (char c : upper(parts[0])) {
    if (is_space(c)) {
      if (!kw.name.empty() && kw.name.back() != ' ') kw.name += ' ';
    } else {
      kw.name += c;
    }
  }
  for (std::size_t i = 1; i < parts.size(); ++i) {
    if (parts[i].empty()) continue;
    const std::size_t eq = parts[i].find('=');
    if (eq == std::string_view::npos) {
      kw.params.emplace_back(upper(parts[i]), std::string());
    } else {
      kw.params.emplace_back(upper(trim(parts[i].substr(0, eq))), unquote(trim(parts[i].substr(eq + 1))));
    }
  }
  return kw;
}

}  // namespace myofem::fem::inp
