/// @file
/// A strict, streaming CSV reader for fogcal's numeric tables (internal to module io): a header
/// row naming the columns, then one row per record, read one row at a time through the line
/// scanner (constant memory). Required and optional columns are checked against the header (a
/// column in neither list is a typo and refused); every row must have as many fields as the
/// header; numbers parse fully and finitely; errors name file:line:column and the column.
/// Comment lines starting with '#' and blank lines are skipped.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/detail/line_scanner.hpp"

namespace fogcal::io::detail {

class CsvReader {
 public:
  /// Opens `path` and reads the header; InputError naming the missing or unknown columns.
  CsvReader(const std::filesystem::path& path, const std::vector<std::string>& required,
            const std::vector<std::string>& optional = {});

  /// Index of a column in the header; -1 when absent.
  int column(std::string_view name) const;
  bool has(std::string_view name) const { return column(name) >= 0; }
  const std::vector<std::string>& header() const { return header_; }

  /// Moves to the next data row; false at the end of the file.
  bool next();
  /// Field `c` of the current row, trimmed.
  std::string_view field(int c) const { return fields_[static_cast<std::size_t>(c)]; }
  /// Field `c` as a finite double (InputError file:line:column naming the column otherwise).
  double number(int c) const;
  /// Field `c` as a finite double with |value| <= max_abs (InputError otherwise).
  double number(int c, double max_abs) const;
  long line_number() const { return scanner_.line_number(); }
  std::size_t rows() const { return rows_; }
  const std::string& source() const { return scanner_.source(); }
  [[noreturn]] void fail(std::string_view what) const { scanner_.fail(what); }
  [[noreturn]] void fail_at(int c, std::string_view what) const {
    scanner_.fail_at(field(c), what);
  }

 private:
  LineScanner scanner_;
  std::vector<std::string> header_;
  std::vector<std::string> what_;  ///< "column 'name'" per column, for error messages
  std::vector<std::string_view> fields_;
  std::size_t rows_ = 0;
};

}  // namespace fogcal::io::detail
