#pragma once
/// @file inp_syntax.hpp
/// The line syntax of Abaqus/CalculiX .inp decks, below the meaning of any
/// keyword: trimming, comma-separated tokens, keyword lines with their
/// parameters, and tokens quoted for messages.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace myofem::fem::inp {

/// Blanks as a deck has them (not newlines: lines are split already).
bool is_space(char c);
std::string_view trim(std::string_view s);
std::string upper(std::string_view s);

/// Splits at commas and trims each piece; "a, b," gives {"a", "b", ""}.
/// @param[out] tokens views into `line` (cleared first)
void split_commas(std::string_view line, std::vector<std::string_view>& tokens);

/// A token for an error message, quoted and cut short if long.
std::string quote_token(std::string_view token);

/// The value without one pair of enclosing double quotes.
std::string unquote(std::string_view value);

/// A keyword line: the name upper case with single spaces ("SOLID SECTION"),
/// parameters as KEY (upper case) and value (as written, unquoted).
struct Keyword {
  std::string name;
  std::vector<std::pair<std::string, std::string>> params;

  /// The parameter's value, nullptr when it is absent.
  const std::string* find(const char* key) const {
    for (const auto& [k, v] : params)
      if (k == key) return &v;
    return nullptr;
  }
};

/// @param[in] text a keyword line without its leading '*'
Keyword parse_keyword(std::string_view text);

}  // namespace myofem::fem::inp
