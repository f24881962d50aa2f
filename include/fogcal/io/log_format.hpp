/// @file
/// The one table of the input formats fogcal reads, and the one format detector every loader
/// uses (io/imu_samples.hpp, io/static_data.hpp, io/imu_reader.hpp, io/allan_input.hpp).
///
/// Each row: the format's name (`--format NAME`), what it holds (position means, samples read
/// whole, or a stream of IMU samples), the extensions that decide it, and a one-line
/// description (docs/formats.md has a section per row; a test checks that it does).
///
/// Detection (`detect_format`), first rule that fires:
///   1. extension: .imu psins, .bin/.bin64 psins-bin64, .bin32 psins-bin32;
///   2. the first line `# fogcal-imu ...`: imu-csv;
///   3. the first line that is not blank and not a comment ('#', '%'), leading UTF-8 BOM
///      dropped: a header starting `position,` or holding `dwell_s` is a positions CSV; a header
///      naming both `t` and `Ngx` a samples CSV; a header whose names map to a time and three
///      gyro columns (io/delimited_csv.hpp) `csv`; a row of 6 numbers a PSINS text log (its
///      header rows), of 7 numbers FRD increments;
///   4. otherwise InputError "unrecognised format" naming the file and the formats.
/// A header-less delimited file is never guessed: give `--format csv --columns ...`.
#pragma once

#include <filesystem>
#include <span>
#include <string_view>

#include "fogcal/core/enum_names.hpp"

namespace fogcal {

enum class LogFormat {
  automatic,
  positions_csv,
  samples_csv,
  imu_csv,
  csv,
  psins,
  psins_bin32,
  psins_bin64,
  increments
};
inline constexpr EnumTable<LogFormat, 9> kLogFormatNames{{{LogFormat::automatic, "auto"},
                                                          {LogFormat::positions_csv, "positions"},
                                                          {LogFormat::samples_csv, "samples-csv"},
                                                          {LogFormat::imu_csv, "imu-csv"},
                                                          {LogFormat::csv, "csv"},
                                                          {LogFormat::psins, "psins"},
                                                          {LogFormat::psins_bin32, "psins-bin32"},
                                                          {LogFormat::psins_bin64, "psins-bin64"},
                                                          {LogFormat::increments, "increments"}}};

inline std::string_view to_string(LogFormat f) {
  return enum_name(kLogFormatNames, f);
}

/// What a format holds.
enum class LogContent {
  positions,  ///< per-position means (recalibrate, inspect)
  samples,    ///< raw samples read whole (the samples CSV)
  stream      ///< raw IMU samples read as a stream (io/imu_reader.hpp)
};

struct LogFormatInfo {
  LogFormat format;
  std::string_view name;        ///< kLogFormatNames
  LogContent content;           ///< what it holds
  std::string_view extensions;  ///< space-separated extensions that decide it, or ""
  std::string_view summary;     ///< one line, for help texts and docs
};

/// Every format but `automatic`, in kLogFormatNames order.
std::span<const LogFormatInfo> log_formats();
/// The row of `format` (not `automatic`).
const LogFormatInfo& log_format_info(LogFormat format);

/// The format of `path` by the rules of the file comment (never `automatic`).
LogFormat detect_format(const std::filesystem::path& path);
/// The format a loader reads: `requested` unless `automatic`; then `csv` when a delimited
/// layout was given (`csv_layout_given`: a column map, delimiter, ... — header-less files
/// cannot be recognised; OptionError when the extension or the `# fogcal-imu` line says the
/// file is a format that states its own layout), else detect_format.
LogFormat resolve_format(const std::filesystem::path& path, LogFormat requested,
                         bool csv_layout_given);

}  // namespace fogcal
