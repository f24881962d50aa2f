/// @file
/// Delimited text logs as vendors and lab scripts write them (`--format csv`, docs/formats.md
/// "Bring your own CSV"): one row per sample, columns in any order, any of the usual
/// delimiters, with or without a header, times in any unit or no time column at all.
///
/// Columns. A column map (`columns`, e.g. "t,gx,gy,gz,ax,ay,az") names the columns in file
/// order; `-` skips one; `temp` (a temperature, deg C) and `position` (a label per sample, the
/// dwell it belongs to) are optional; the accelerometer columns are all three or none; `t` may
/// be absent when `rate_hz` gives the sample rate. Columns beyond the map are ignored. Without
/// a map the header row is matched case-insensitively against the usual spellings
/// (csv_column_of_name: time/timestamp/t/t_s/sec..., gyro_x/gx/wx/omega_x/Ngx...,
/// acc_x/ax/fx/accel_x..., temp/temperature, position/pos/label/dwell); unknown names are
/// skipped; a name mapped twice is refused.
///
/// Delimiter: `,` `;` tab or runs of spaces; `automatic` picks, from the first data or header
/// line, the first of `,` `;` tab that occurs, else spaces. Quotes are not interpreted (a
/// numeric log has none). `skip_rows` lines are dropped first; then blank lines and lines
/// starting with '#' are skipped anywhere. With a map the first remaining line is a header (and
/// skipped) when a mapped field of it is not a number, else the first data row: header-less
/// files need a map. CRLF line breaks
/// and a leading UTF-8 byte-order mark are accepted.
///
/// Units. Time: s, ms, us or ns (converted to s); with `rate_hz` sample k (0-based) is stamped
/// (k + 1) / rate_hz, the end of its interval. Samples are rates by default: gyro counts (raw FOG
/// outputs), deg/h, deg/s or rad/s; accelerometer m/s^2 or g. With `increments` every sensor
/// column is the integral over the sample interval: gyro counts or rad, accelerometer m/s.
/// The samples are delivered as an IMU stream (io/imu_reader.hpp) in those units (kind rate or
/// increment), so every consumer converts them exactly as it converts the other IMU logs.
///
/// Checks (InputError naming file:line:column and the column): every mapped field a finite
/// number (inf, nan, 1e999 and text refused), the row as long as the map needs, time strictly
/// increasing. Usual mistakes are caught from the first rows (up to 4096): when no time unit
/// was given, a median time step of 1 s or more (times in ms? give `time_unit`) or under 1 us
/// (check_time_step, io/imu_samples.hpp; a declared unit is believed); at a static start
/// (accelerometer mean norm within 3 % of g), an accelerometer norm of ~1 declared m/s^2 or ~9.8
/// declared g, and physical gyro rates whose mean norm is ~57.3x, 1/57.3x, 3600x or 1/3600x the
/// Earth rate (rad/deg or h/s mix-up) or ~dt x or 1/dt x it (increments declared as rates or the
/// reverse).
///
/// Memory: a chunk of samples at a time; labels and temperatures are kept only when asked
/// (`keep_labels`, whole-log reads).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/io/imu_log.hpp"
#include "fogcal/io/imu_reader.hpp"

namespace fogcal {

enum class CsvDelimiter { automatic, comma, semicolon, tab, space };
inline constexpr EnumTable<CsvDelimiter, 5> kCsvDelimiterNames{{{CsvDelimiter::automatic, "auto"},
                                                                {CsvDelimiter::comma, ","},
                                                                {CsvDelimiter::semicolon, ";"},
                                                                {CsvDelimiter::tab, "tab"},
                                                                {CsvDelimiter::space, "space"}}};

enum class TimeUnit { s, ms, us, ns };
inline constexpr EnumTable<TimeUnit, 4> kTimeUnitNames{
    {{TimeUnit::s, "s"}, {TimeUnit::ms, "ms"}, {TimeUnit::us, "us"}, {TimeUnit::ns, "ns"}}};

/// What a column holds.
enum class CsvColumn { skip, t, gx, gy, gz, ax, ay, az, temp, position };
inline constexpr EnumTable<CsvColumn, 10> kCsvColumnNames{{{CsvColumn::skip, "-"},
                                                           {CsvColumn::t, "t"},
                                                           {CsvColumn::gx, "gx"},
                                                           {CsvColumn::gy, "gy"},
                                                           {CsvColumn::gz, "gz"},
                                                           {CsvColumn::ax, "ax"},
                                                           {CsvColumn::ay, "ay"},
                                                           {CsvColumn::az, "az"},
                                                           {CsvColumn::temp, "temp"},
                                                           {CsvColumn::position, "position"}}};

struct DelimitedCsvOptions {
  /// Column map in file order ("t,gx,gy,gz,ax,ay,az", '-' skips); empty: from the header row.
  std::string columns;
  CsvDelimiter delimiter = CsvDelimiter::automatic;
  int skip_rows = 0;                  ///< lines dropped before the header / first data row
  std::optional<TimeUnit> time_unit;  ///< unset: s, with the "times in ms?" check; set: believed
  double rate_hz = 0.0;               ///< > 0: no time column, t_k = (k + 1) / rate_hz
  GyroUnit gyro_unit =
      GyroUnit::counts;  ///< rates: counts|deg/h|deg/s|rad/s; increments: counts|rad
  AccelUnit accel_unit = AccelUnit::mps2;  ///< rates: m/s^2|g; increments: m/s
  bool increments = false;                 ///< every sensor column is an increment
  bool keep_labels = false;                ///< keep the position labels and temperatures
  void validate() const;                   ///< OptionError naming the field
  /// True when any layout option differs from the defaults (columns, delimiter, rows, time).
  bool layout_given() const;
};

/// `layout` with the units of a loader's options (which hold them for every format).
DelimitedCsvOptions with_units(DelimitedCsvOptions layout, GyroUnit gyro_unit, AccelUnit accel_unit,
                               bool increments);

/// The column a header name stands for (case-insensitive, spaces/'-' as '_', a unit suffix in
/// brackets or after the last '_' such as `[deg/s]` or `_dps` ignored); `skip` when unknown.
CsvColumn csv_column_of_name(std::string_view name);
/// Parses a column map; OptionError naming `field` for an unknown name, a repeated one,
/// gyro axes not all three, accelerometer axes neither three nor none.
std::vector<CsvColumn> parse_csv_columns(std::string_view map, std::string_view field);
/// True when `line` (the first data line of a file) is a header whose names map to three gyro
/// axes and a time column (format detection, io/log_format.hpp).
bool is_delimited_header(std::string_view line);

/// A delimited log read whole: the samples with the position labels and temperatures when the
/// map has them.
struct DelimitedLog {
  RawImuLog log;
  std::optional<std::vector<std::string>> labels;
  std::optional<std::vector<double>> temp_c;
};

/// Opens a stream over a delimited log (InputError for a missing file, a header that does not
/// map, the checks of the file comment; OptionError for bad options).
std::unique_ptr<ImuReader> open_delimited_csv(const std::filesystem::path& path,
                                              const DelimitedCsvOptions& options);
/// Reads a delimited log whole (labels and temperatures kept).
DelimitedLog read_delimited_csv(const std::filesystem::path& path, DelimitedCsvOptions options);

}  // namespace fogcal
