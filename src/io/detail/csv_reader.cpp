#include "io/detail/csv_reader.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace fogcal::io::detail {

namespace {

bool skip(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

}  // namespace

CsvReader::CsvReader(const std::filesystem::path& path, const std::vector<std::string>& required,
                     const std::vector<std::string>& optional)
    : scanner_(path) {
  std::string_view line;
  while (scanner_.next(line) && skip(line)) {
  }
  if (scanner_.line_number() == 0 || skip(line)) scanner_.fail("empty file (no header row)");
  split(line, ',', fields_);
  for (const auto f : fields_) {
    header_.emplace_back(f);
    what_.push_back(fmt::format("column '{}'", f));
  }
  std::vector<std::string> missing;
  for (const auto& name : required) {
    if (column(name) < 0) missing.push_back(name);
  }
  if (!missing.empty()) {
    scanner_.fail(fmt::format("header lacks column(s) {}; expected header '{}'",
                              fmt::join(missing, ", "), fmt::join(required, ",")));
  }
  for (const std::string& h : header_) {
    const bool known = std::find(required.begin(), required.end(), h) != required.end() ||
                       std::find(optional.begin(), optional.end(), h) != optional.end();
    if (!known) {
      scanner_.fail(fmt::format(
          "unknown column '{}'; expected '{}'{}", h, fmt::join(required, ","),
          optional.empty() ? std::string()
                           : fmt::format(" optionally with {}", fmt::join(optional, ","))));
    }
    if (std::count(header_.begin(), header_.end(), h) > 1) {
      scanner_.fail(fmt::format("column '{}' appears twice", h));
    }
  }
}

int CsvReader::column(std::string_view name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

bool CsvReader::next() {
  std::string_view line;
  while (scanner_.next(line)) {
    if (skip(line)) continue;
    split(line, ',', fields_);
    if (fields_.size() != header_.size()) {
      scanner_.fail(fmt::format(
          "expected {} fields, found {}{}", header_.size(), fields_.size(),
          scanner_.unterminated() ? " (truncated last line)" : " (truncated or malformed line)"));
    }
    ++rows_;
    return true;
  }
  return false;
}

double CsvReader::number(int c) const {
  return scanner_.number(field(c), what_[static_cast<std::size_t>(c)]);
}

double CsvReader::number(int c, double max_abs) const {
  return scanner_.number(field(c), what_[static_cast<std::size_t>(c)], max_abs);
}

}  // namespace fogcal::io::detail
