/// @file
/// Safe output: nothing half-written, nothing overwritten without --force. Content goes to a
/// temporary file beside the target and is renamed into place only when complete; a writer
/// destroyed before `commit` (an exception on the way) removes the temporary file.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace fogcal {

/// Throws InputError if `path` exists and `force` is false, or if its folder does not exist.
void check_output_path(const std::filesystem::path& path, bool force);

/// A streaming, atomic output file: `write` appends (buffered), `commit` renames into place.
class AtomicOutputFile {
 public:
  /// Checks the path (check_output_path) and opens the temporary file; InputError on failure.
  AtomicOutputFile(std::filesystem::path path, bool force);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  void write(std::string_view text);
  /// Flushes, closes and renames the file into place; InputError when any write failed.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  void flush();
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  bool ok_ = true;
  bool committed_ = false;
};

/// Writes `content` atomically (AtomicOutputFile). Checks the path first.
void write_text_file(const std::filesystem::path& path, std::string_view content, bool force);

/// Reads a whole text file; InputError naming the file when it cannot be read.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace fogcal
