#include "io/detail/line_scanner.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/input_file.hpp"

namespace fogcal::io::detail {

namespace fs = std::filesystem;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

void split(std::string_view line, char sep, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t at = line.find(sep, start);
    out.push_back(trim(line.substr(start, at == std::string_view::npos ? at : at - start)));
    if (at == std::string_view::npos) break;
    start = at + 1;
  }
}

void split_whitespace(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  auto sep = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; };
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && sep(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !sep(line[j])) ++j;
    out.push_back(line.substr(i, j - i));
    i = j;
  }
}

bool parse_double(std::string_view text, double& value) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

LineScanner::LineScanner(const fs::path& path, std::size_t buffer_bytes) : source_(path.string()) {
  file_bytes_ = static_cast<std::size_t>(check_input_file(path));
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) throw_input_error(source_, 0, "cannot be opened for reading");
  // A small file needs no more than its size (+1 to see the end in the first read); the
  // buffer grows for longer lines anyway.
  const std::size_t most = std::max<std::size_t>(buffer_bytes, 4096);
  buf_.resize(std::clamp<std::size_t>(file_bytes_ + 1, 4096, most));
}

LineScanner::~LineScanner() {
  if (file_ != nullptr) std::fclose(file_);
}

bool LineScanner::refill() {
  if (eof_) return false;
  // Keep the unread tail, then fill the rest of the buffer (growing it for very long lines).
  const std::size_t tail = end_ - begin_;
  if (begin_ > 0) {
    std::memmove(buf_.data(), buf_.data() + begin_, tail);
    begin_ = 0;
    end_ = tail;
  }
  if (end_ == buf_.size()) {
    if (buf_.size() >= kMaxLineBytes) {
      throw_input_error(source_, line_ + 1,
                        fmt::format("a line longer than {} MiB: not a text log (a binary file? "
                                    "then give its --format)",
                                    kMaxLineBytes >> 20));
    }
    buf_.resize(2 * buf_.size());
  }
  const std::size_t got = std::fread(buf_.data() + end_, 1, buf_.size() - end_, file_);
  if (got == 0) {
    if (std::ferror(file_)) throw_input_error(source_, line_ + 1, "read error");
    eof_ = true;
    return false;
  }
  end_ += got;
  return true;
}

std::string_view LineScanner::first_line_fix(std::string_view line) {
  // A UTF-8 byte-order mark (spreadsheet exports) is not part of the first field.
  if (line_ == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") {
    line.remove_prefix(3);
    current_ = line;
  }
  return line;
}

bool LineScanner::next(std::string_view& line) {
  std::size_t scanned = begin_;  // no '\n' before here
  while (true) {
    const void* nl =
        end_ > scanned ? std::memchr(buf_.data() + scanned, '\n', end_ - scanned) : nullptr;
    if (nl != nullptr) {
      const std::size_t at = static_cast<std::size_t>(static_cast<const char*>(nl) - buf_.data());
      std::size_t stop = at;
      if (stop > begin_ && buf_[stop - 1] == '\r') --stop;
      current_ = std::string_view(buf_.data() + begin_, stop - begin_);
      consumed_ += at + 1 - begin_;
      begin_ = at + 1;
      ++line_;
      unterminated_ = false;
      line = first_line_fix(current_);
      return true;
    }
    const std::size_t offset = end_ - begin_;
    if (!refill()) break;
    scanned = begin_ + offset;
  }
  if (begin_ >= end_) return false;
  // The last line has no line break.
  std::size_t stop = end_;
  if (stop > begin_ && buf_[stop - 1] == '\r') --stop;
  current_ = std::string_view(buf_.data() + begin_, stop - begin_);
  consumed_ += end_ - begin_;
  begin_ = end_;
  ++line_;
  unterminated_ = true;
  line = first_line_fix(current_);
  return true;
}

void LineScanner::fail(std::string_view what) const {
  throw_input_error(source_, line_, what);
}

void LineScanner::fail_at(std::string_view token, std::string_view what) const {
  long column = 1;
  if (token.data() >= current_.data() && token.data() <= current_.data() + current_.size()) {
    column = static_cast<long>(token.data() - current_.data()) + 1;
  }
  throw_input_error(source_, line_, column, what);
}

double LineScanner::number(std::string_view token, std::string_view what) const {
  double v = 0.0;
  if (!parse_double(token, v)) {
    fail_at(token,
            fmt::format("{}expected a finite number, got '{}'",
                        what.empty() ? "" : fmt::format("{}: ", what), printable(trim(token))));
  }
  return v;
}

double LineScanner::number(std::string_view token, std::string_view what, double max_abs) const {
  const double v = number(token, what);
  if (std::abs(v) > max_abs) {
    fail_at(token, fmt::format("{}{} is out of range (|value| > {:g})",
                               what.empty() ? "" : fmt::format("{}: ", what), v, max_abs));
  }
  return v;
}

}  // namespace fogcal::io::detail
