#include "fogcal/io/log_format.hpp"

#include <array>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/input_file.hpp"
#include "fogcal/io/delimited_csv.hpp"
#include "io/detail/line_scanner.hpp"

namespace fogcal {

namespace {

// Adding a format: a row here (and its enumerator and name), its reader, a rule in
// detect_format when it can be recognised, a fuzz harness, a docs/formats.md section.
constexpr std::array<LogFormatInfo, 8> kLogFormatTable{{
    {LogFormat::positions_csv, "positions", LogContent::positions, "",
     "positions CSV: per-position mean outputs, header position,dwell_s,Ngx,Ngy,Ngz"},
    {LogFormat::samples_csv, "samples-csv", LogContent::samples, "",
     "samples CSV: t,Ngx,Ngy,Ngz[,ax,ay,az][,position], one row per raw sample"},
    {LogFormat::imu_csv, "imu-csv", LogContent::stream, "",
     "fogcal IMU CSV: '# fogcal-imu' line stating kind, units and dt, then t_s,gx,gy,gz,ax,ay,az"},
    {LogFormat::csv, "csv", LogContent::stream, "",
     "delimited text with a column map or recognised header names (bring your own CSV)"},
    {LogFormat::psins, "psins", LogContent::stream, ".imu",
     "PSINS text log: three header rows, then integer counts"},
    {LogFormat::psins_bin32, "psins-bin32", LogContent::stream, ".bin32",
     "PSINS binary log of float32 records (increments, time)"},
    {LogFormat::psins_bin64, "psins-bin64", LogContent::stream, ".bin .bin64",
     "PSINS binary log of float64 records (increments, time)"},
    {LogFormat::increments, "increments", LogContent::stream, "",
     "FRD text increments: t_s dtheta_x,y,z (rad) dv_x,y,z (m/s)"},
}};

bool has_extension(std::string_view list, std::string_view ext) {
  if (ext.empty()) return false;
  std::size_t p = 0;
  while (p < list.size()) {
    const std::size_t q = std::min(list.find(' ', p), list.size());
    if (list.substr(p, q - p) == ext) return true;
    p = q + 1;
  }
  return false;
}

// The number of fields of a line when every one is a number, else 0.
std::size_t numeric_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  io::detail::split_whitespace(line, fields);
  double v = 0.0;
  for (const std::string_view f : fields) {
    if (!io::detail::parse_double(f, v)) return 0;
  }
  return fields.size();
}

bool header_has(std::string_view line, std::string_view name) {
  std::vector<std::string_view> fields;
  io::detail::split(line, ',', fields);
  for (const std::string_view f : fields) {
    if (f == name) return true;
  }
  return false;
}

}  // namespace

std::span<const LogFormatInfo> log_formats() {
  return kLogFormatTable;
}

const LogFormatInfo& log_format_info(LogFormat format) {
  for (const LogFormatInfo& f : kLogFormatTable) {
    if (f.format == format) return f;
  }
  throw_option_error("format", "'auto' is not a format");
}

namespace {

std::optional<LogFormat> by_extension(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  for (const LogFormatInfo& f : kLogFormatTable) {
    if (has_extension(f.extensions, ext)) return f.format;
  }
  return std::nullopt;
}

}  // namespace

LogFormat detect_format(const std::filesystem::path& path) {
  if (const auto f = by_extension(path)) return *f;
  io::detail::LineScanner scan(path, 1u << 16);
  std::string_view line;
  for (int k = 0; k < 1000 && scan.next(line); ++k) {  // the scanner drops a BOM
    const std::string_view t = io::detail::trim(line);
    if (t.rfind("# fogcal-imu", 0) == 0) return LogFormat::imu_csv;
    if (t.empty() || t.front() == '#' || t.front() == '%') continue;
    if (t.rfind("position,", 0) == 0 || header_has(t, "dwell_s")) return LogFormat::positions_csv;
    if (header_has(t, "t") && header_has(t, "Ngx")) return LogFormat::samples_csv;
    if (is_delimited_header(t)) return LogFormat::csv;
    const std::size_t numbers = numeric_fields(t);
    if (numbers == 6) return LogFormat::psins;  // its first header row
    if (numbers == 7) return LogFormat::increments;
    break;
  }
  throw_input_error(path.string(), scan.line_number(),
                    "unrecognised format: expected a positions CSV (header position,dwell_s,Ngx,"
                    "Ngy,Ngz), a samples CSV (header t,Ngx,Ngy,Ngz), a fogcal IMU CSV, a CSV "
                    "whose header names a time and three gyro columns (time,gx,gy,gz,...), a "
                    "PSINS log (.imu, .bin) or FRD increments; for another layout give --format "
                    "csv --columns t,gx,gy,gz,ax,ay,az");
}

LogFormat resolve_format(const std::filesystem::path& path, LogFormat requested,
                         bool csv_layout_given) {
  if (requested != LogFormat::automatic) return requested;
  if (!csv_layout_given) return detect_format(path);
  // A layout flag names a delimited file, unless the file states its own layout.
  std::optional<LogFormat> own = by_extension(path);
  if (!own && read_first_line(path).rfind("# fogcal-imu", 0) == 0) own = LogFormat::imu_csv;
  if (own) {
    throw_option_error("format",
                       fmt::format("'{}' is a {} file ({}), which states its own layout: the "
                                   "delimited-CSV flags (--columns, --delimiter, --skip-rows, "
                                   "--time-unit, --rate) do not apply (--format csv reads it as "
                                   "delimited text all the same)",
                                   path.string(), to_string(*own), log_format_info(*own).summary));
  }
  return LogFormat::csv;
}

}  // namespace fogcal
