/// @file
/// Exceptions thrown at the library's boundaries. Invalid user input (files, options) throws
/// `InputError` (file:line context) or `OptionError` (the field name); the CLI turns them into
/// `error: ...` and a non-zero exit.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace fogcal {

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
