/// @file
/// The reader core every text format of fogcal is read with (internal to module io): a
/// chunked line scanner (constant memory whatever the file size), one tokeniser, one `trim`
/// and one strict number parser whose errors name file:line:column.
///
/// Conventions: a line ends at '\n'; a trailing '\r' is dropped (CRLF files). A last line
/// without '\n' is returned and flagged `unterminated()` (a truncated file says so).
/// Numbers: the whole token must parse (std::from_chars, an optional leading '+'); NaN and
/// infinity are refused.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace fogcal::io::detail {

/// Removes spaces, tabs and '\r' at both ends.
std::string_view trim(std::string_view s);

/// Splits at every `sep` (CSV: ','), each field trimmed. An empty line gives one empty field.
void split(std::string_view line, char sep, std::vector<std::string_view>& out);
/// Splits at runs of whitespace (and commas): the PSINS / increments text style.
void split_whitespace(std::string_view line, std::vector<std::string_view>& out);

/// Parses `token` fully as a finite double; false otherwise.
bool parse_double(std::string_view token, double& value);

class LineScanner {
 public:
  /// Opens `path`; InputError "file: no such file" / "is a directory" / "cannot be opened".
  explicit LineScanner(const std::filesystem::path& path, std::size_t buffer_bytes = 1u << 20);
  ~LineScanner();
  LineScanner(const LineScanner&) = delete;
  LineScanner& operator=(const LineScanner&) = delete;

  /// The next line (without its line break); false at the end of the file.
  bool next(std::string_view& line);
  /// 1-based number of the line last returned (0 before the first).
  long line_number() const { return line_; }
  /// True when the line last returned had no line break (the file ends in the middle of it).
  bool unterminated() const { return unterminated_; }
  const std::string& source() const { return source_; }
  /// Bytes consumed so far, and the file's size (for progress reports).
  std::size_t bytes_read() const { return consumed_; }
  std::size_t file_bytes() const { return file_bytes_; }
  double fraction_read() const {
    return file_bytes_ > 0 ? static_cast<double>(consumed_) / static_cast<double>(file_bytes_)
                           : 1.0;
  }

  /// Throws InputError "file:line: what" for the line last returned.
  [[noreturn]] void fail(std::string_view what) const;
  /// Throws InputError "file:line:column: what"; the column is that of `token`, a view into the
  /// line last returned.
  [[noreturn]] void fail_at(std::string_view token, std::string_view what) const;
  /// `token` (a view into the line last returned) as a finite double, else InputError
  /// "file:line:column: <what> expected a finite number, got '...'".
  double number(std::string_view token, std::string_view what) const;
  /// As number(), and |value| <= max_abs, else InputError "...: out of range: |v| > max_abs"
  /// (a value that overflows what is computed from it, e.g. a norm, is refused here).
  double number(std::string_view token, std::string_view what, double max_abs) const;

 private:
  bool refill();
  std::string_view first_line_fix(std::string_view line);
  static constexpr std::size_t kMaxLineBytes = std::size_t{64} << 20;
  std::string source_;
  std::FILE* file_ = nullptr;
  std::vector<char> buf_;
  std::size_t begin_ = 0;  // unread data is buf_[begin_, end_)
  std::size_t end_ = 0;
  bool eof_ = false;
  long line_ = 0;
  bool unterminated_ = false;
  std::string_view current_;
  std::size_t consumed_ = 0;
  std::size_t file_bytes_ = 0;
};

}  // namespace fogcal::io::detail
