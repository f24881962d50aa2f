/// @file
/// Reading JSON input: the file, and typed values whose errors name the file and the key.
/// Only fogcal's own error types leave these functions (nlohmann's exceptions are translated).
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace fogcal {

/// Writing: `v`, or null when it is not finite (JSON has no NaN or infinity).
inline nlohmann::ordered_json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

/// Parses `path` as JSON; InputError "file: not valid JSON (...)" (also for numbers beyond the
/// double range, e.g. 1e400) or "no such file".
nlohmann::json read_json_file(const std::filesystem::path& path);

/// `v` as a finite number; InputError "source: 'key' must be a number" otherwise.
double json_number(const nlohmann::json& v, std::string_view source, std::string_view key);

/// `v` as an integer in [lo, hi]: 2.7, 1e300 or -1.5 are refused (not rounded, not wrapped);
/// an integral float such as 3.0 is accepted.
std::int64_t json_integer(const nlohmann::json& v, std::string_view source, std::string_view key,
                          std::int64_t lo, std::int64_t hi);

/// `v` as a seed: an integer in [0, 2^64 - 1].
std::uint64_t json_seed(const nlohmann::json& v, std::string_view source, std::string_view key);

/// `v` as a string; InputError "source: 'key' must be a string" otherwise.
std::string json_string(const nlohmann::json& v, std::string_view source, std::string_view key);

/// InputError "source: unexpected JSON content (what)".
[[noreturn]] void throw_json_error(std::string_view source, std::string_view what);

/// Runs `parse()`, translating any nlohmann exception that escapes it into an InputError that
/// names `source` (a wrong type deep in a structure still names its file).
template <typename F>
auto with_json_errors(std::string_view source, F&& parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const nlohmann::json::exception& e) {
    throw_json_error(source, e.what());
  }
}

}  // namespace fogcal
