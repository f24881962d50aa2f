/// @file
/// Names of enumerations, written once as a table per enum: the library prints and parses
/// them through the table, and the CLI takes its choices (help texts, allowed values) from the
/// same table, so a new enumerator touches one line.
///
///   inline constexpr EnumTable<Colour, 2> kColourNames{{{Colour::red, "red"},
///                                                       {Colour::blue, "blue"}}};
///   enum_name(kColourNames, c);  parse_enum(kColourNames, "red", "--colour");
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fogcal/core/error.hpp"

namespace fogcal {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

template <typename E, std::size_t N>
using EnumTable = std::array<EnumName<E>, N>;

/// The name of `value` ("?" for a value not in the table).
template <typename E, std::size_t N>
constexpr std::string_view enum_name(const EnumTable<E, N>& table, E value) {
  for (const auto& e : table) {
    if (e.value == value) return e.name;
  }
  return "?";
}

/// Every name, in table order.
template <typename E, std::size_t N>
std::vector<std::string> enum_names(const EnumTable<E, N>& table) {
  std::vector<std::string> out;
  for (const auto& e : table) out.emplace_back(e.name);
  return out;
}

/// "a | b | c", for help texts and error messages.
template <typename E, std::size_t N>
std::string enum_choices(const EnumTable<E, N>& table) {
  std::string s;
  for (const auto& e : table) {
    if (!s.empty()) s += " | ";
    s += e.name;
  }
  return s;
}

/// The value named `text`; OptionError "option 'field': 'text' is not one of a | b | c".
template <typename E, std::size_t N>
E parse_enum(const EnumTable<E, N>& table, std::string_view text, std::string_view field) {
  for (const auto& e : table) {
    if (e.name == text) return e.value;
  }
  throw_unknown_name(field, text, enum_choices(table));
}

}  // namespace fogcal
