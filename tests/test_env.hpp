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

/// First statement of a test that only runs in the Release build: a statistical study or a
/// determinism check over long logs, whose code paths smaller tests take under the sanitizers.
/// Skipped (and said so) under FOGCAL_SANITIZED=1.
#define FOGCAL_RELEASE_ONLY(why)                                      \
  if (::fogcal::testing::sanitized())                                 \
  GTEST_SKIP() << "Release only (" why                                \
                  "): its code paths run in smaller tests under the " \
                  "sanitizers"
