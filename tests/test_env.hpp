// What every test program may ask about its environment.
#pragma once

#include <cstdlib>
#include <string_view>

namespace fogcal::testing {

/// True under the sanitizer build's ctest (FOGCAL_SANITIZED=1): the heavy statistical tests
/// then use fewer runs or shorter logs -- the code paths are what the sanitizers check.
inline bool sanitized() {
  const char* v = std::getenv("FOGCAL_SANITIZED");
  return v != nullptr && std::string_view(v) == "1";
}

}  // namespace fogcal::testing
