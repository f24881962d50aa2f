/// @file
/// The one helper of the libFuzzer harnesses: fogcal's readers take paths, so each input is
/// written to a temporary file (one per process and file name suffix, rewritten per input) and
/// the reader is called on it. Only fogcal's own error types (InputError, OptionError) are the
/// expected outcome of bad input and are caught; anything else (a std::exception from a third-
/// party library, bad_alloc, length_error), a crash or UB escapes so that libFuzzer reports it.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <system_error>

#include "fogcal/core/error.hpp"

namespace fogcal::fuzz {

/// A temporary file named .../fogcal-fuzz-XXXXXX<suffix>, removed at exit.
class TempInput {
 public:
  explicit TempInput(const std::string& suffix) {
    const char* dir = std::getenv("TMPDIR");
    std::string name = std::string(dir && *dir ? dir : "/tmp") + "/fogcal-fuzz-XXXXXX" + suffix;
    const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
    if (fd < 0) std::abort();
    ::close(fd);
    path_ = name;
  }
  ~TempInput() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TempInput(const TempInput&) = delete;
  TempInput& operator=(const TempInput&) = delete;

  /// Replaces the file's content by `data` and returns its path.
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f) std::abort();
    if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
    if (std::fclose(f) != 0) std::abort();
    return path_;
  }

 private:
  std::filesystem::path path_;
};

/// The process's temporary file for `suffix` (e.g. ".csv"; the readers detect formats by it).
inline TempInput& temp_input(const std::string& suffix) {
  static std::map<std::string, TempInput> files;
  auto it = files.find(suffix);
  if (it == files.end()) it = files.try_emplace(suffix, suffix).first;
  return it->second;
}

/// Writes the input to the temporary file of `suffix` and calls `read(path)`; fogcal's own
/// errors are the accepted outcome of bad input, everything else propagates.
template <typename Read>
int run_reader(const std::uint8_t* data, std::size_t size, const std::string& suffix, Read&& read) {
  const std::filesystem::path& path = temp_input(suffix).write(data, size);
  try {
    read(path);
  } catch (const fogcal::InputError&) {
  } catch (const fogcal::OptionError&) {
  }
  return 0;
}

}  // namespace fogcal::fuzz
