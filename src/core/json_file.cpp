#include "fogcal/core/json_file.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"

namespace fogcal {

namespace {

// nlohmann's "[json.exception.type_error.302] type must be ..." without the bracketed tag.
std::string_view plain(std::string_view what) {
  if (what.rfind("[json.exception.", 0) == 0) {
    const std::size_t close = what.find("] ");
    if (close != std::string_view::npos) what.remove_prefix(close + 2);
  }
  return what;
}

}  // namespace

nlohmann::json read_json_file(const std::filesystem::path& path) {
  const std::string text = read_text_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw_input_error(path.string(), 0,
                      fmt::format("not valid JSON ({})", printable(plain(e.what()), 200)));
  }
}

void throw_json_error(std::string_view source, std::string_view what) {
  throw_input_error(source, 0,
                    fmt::format("unexpected JSON content ({})", printable(plain(what), 200)));
}

double json_number(const nlohmann::json& v, std::string_view source, std::string_view key) {
  if (!v.is_number()) {
    throw_input_error(source, 0, fmt::format("'{}' must be a number, not {}", key, v.type_name()));
  }
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw_input_error(source, 0, fmt::format("'{}' must be finite", key));
  return d;
}

std::int64_t json_integer(const nlohmann::json& v, std::string_view source, std::string_view key,
                          std::int64_t lo, std::int64_t hi) {
  if (v.is_number_integer()) {
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) {
      throw_input_error(source, 0,
                        fmt::format("'{}' = {} is outside [{}, {}]", key, v.dump(), lo, hi));
    }
    const std::int64_t i = v.get<std::int64_t>();
    if (i < lo || i > hi) {
      throw_input_error(source, 0, fmt::format("'{}' = {} is outside [{}, {}]", key, i, lo, hi));
    }
    return i;
  }
  const double d = json_number(v, source, key);
  if (d != std::floor(d)) {
    throw_input_error(source, 0, fmt::format("'{}' = {} must be a whole number", key, v.dump()));
  }
  if (d < static_cast<double>(lo) || d > static_cast<double>(hi)) {
    throw_input_error(source, 0,
                      fmt::format("'{}' = {} is outside [{}, {}]", key, v.dump(), lo, hi));
  }
  return static_cast<std::int64_t>(d);
}

std::uint64_t json_seed(const nlohmann::json& v, std::string_view source, std::string_view key) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>();
  return static_cast<std::uint64_t>(
      json_integer(v, source, key, 0, std::numeric_limits<std::int64_t>::max()));
}

std::string json_string(const nlohmann::json& v, std::string_view source, std::string_view key) {
  if (!v.is_string()) {
    throw_input_error(source, 0, fmt::format("'{}' must be a string, not {}", key, v.type_name()));
  }
  return v.get<std::string>();
}

}  // namespace fogcal
