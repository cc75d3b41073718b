#pragma once
/// @file choices.hpp
/// A setting with a fixed set of values is an enum; its Choices are the
/// words a scene spells them with, in one table that the reader parses, the
/// fingerprint and `info` print, and error messages list. Each such enum E
/// has a constexpr `choices_of(E)` beside it, found by argument-dependent
/// lookup.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace myofem {

template <class Enum, std::size_t N>
struct Choices {
  std::array<std::pair<Enum, std::string_view>, N> entries;

  /// The scene's word for `value`.
  constexpr std::string_view name(Enum value) const {
    for (const auto& [choice, word] : entries)
      if (choice == value) return word;
    return "?";
  }
  /// The value a word names; nullopt for a word not in the table.
  constexpr std::optional<Enum> parse(std::string_view word) const {
    for (const auto& [choice, name] : entries)
      if (name == word) return choice;
    return std::nullopt;
  }
  /// "\"a\", \"b\" or \"c\"", for messages.
  std::string listing() const {
    std::string out;
    for (std::size_t i = 0; i < N; ++i) {
      if (i > 0) out += i + 1 == N ? " or " : ", ";
      out += '"' + std::string(entries[i].second) + '"';
    }
    return out;
  }
};

/// The scene's word for an enum value that has choices_of.
template <class Enum>
constexpr std::string_view choice_name(Enum value) {
  return choices_of(value).name(value);
}

}  // namespace myofem
