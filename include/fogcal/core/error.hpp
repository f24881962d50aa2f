/// @file
/// Exceptions thrown at the library's boundaries. Invalid user input (files, options) throws
/// `InputError` (file:line context) or `OptionError` (the field name); the CLI turns them into
/// `error: ...` and a non-zero exit.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fogcal {

/// The CLI's exit codes, one per class of outcome (README "Exit codes", `fogcal --help`).
namespace exit_codes {
inline constexpr int ok = 0;        ///< done
inline constexpr int internal = 1;  ///< an unexpected failure inside fogcal (a bug: report it)
inline constexpr int usage = 2;     ///< the command line cannot be parsed (unknown command, flag)
inline constexpr int warning = 3;   ///< done, with warnings, and `--strict` was given
inline constexpr int input = 4;     ///< an input file or data set cannot be used (InputError)
inline constexpr int option = 5;    ///< an option value is out of range (OptionError)
}  // namespace exit_codes

/// A file or data set that cannot be used: the message names the file and, where it applies,
/// the line and field, and says what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An option outside its valid range: the message names the option field and its bad value.
class OptionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// `text` fit to be echoed in one message line: control and non-ASCII bytes as \xNN, at most
/// `max_chars` characters kept, then "... (N bytes)".
std::string printable(std::string_view text, std::size_t max_chars = 48);

/// "file:line: what" (line <= 0 omits the line).
[[noreturn]] void throw_input_error(std::string_view file, long line, std::string_view what);
/// "file:line:column: what".
[[noreturn]] void throw_input_error(std::string_view file, long line, long column,
                                    std::string_view what);

/// "option 'field': what".
[[noreturn]] void throw_option_error(std::string_view field, std::string_view what);

/// "option 'field': 'text' is not one of <choices>".
[[noreturn]] void throw_unknown_name(std::string_view field, std::string_view text,
                                     std::string_view choices);

/// Throws OptionError unless lo <= value <= hi (and value is finite).
void require_in_range(std::string_view field, double value, double lo, double hi);

/// Throws OptionError unless value > 0 (and finite).
void require_positive(std::string_view field, double value);

}  // namespace fogcal
