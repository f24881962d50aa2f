#include "fogcal/core/error.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

namespace fogcal {

std::string printable(std::string_view text, std::size_t max_chars) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max_chars) {
      out += fmt::format("... ({} bytes)", text.size());
      break;
    }
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += fmt::format("\\x{:02X}", c);
    }
  }
  return out;
}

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
