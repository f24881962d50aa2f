#include "fogcal/core/error.hpp"

#include <cmath>

#include <fmt/format.h>

namespace fogcal {

void throw_input_error(std::string_view file, long line, std::string_view what) {
  if (line > 0) throw InputError(fmt::format("{}:{}: {}", file, line, what));
  throw InputError(fmt::format("{}: {}", file, what));
}

void throw_input_error(std::string_view file, long line, long column, std::string_view what) {
  throw InputError(fmt::format("{}:{}:{}: {}", file, line, column, what));
}

void throw_option_error(std::string_view field, std::string_view what) {
  throw OptionError(fmt::format("option '{}': {}", field, what));
}

void throw_unknown_name(std::string_view field, std::string_view text, std::string_view choices) {
  throw_option_error(field, fmt::format("'{}' is not one of {}", text, choices));
}

void require_in_range(std::string_view field, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    throw_option_error(field, fmt::format("{} is outside [{}, {}]", value, lo, hi));
  }
}

void require_positive(std::string_view field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw_option_error(field, fmt::format("{} must be a positive number", value));
  }
}

}  // namespace fogcal
