/// @file
/// Turns any supported input into multi-position static data: a positions CSV is read as is;
/// a samples CSV, a delimited CSV or an IMU log (PSINS text/binary, IMU CSV) is split into static
/// positions (by its `position` labels or, without labels, by automatic static-segment detection)
/// and robustly averaged.
///
/// Units. The data's outputs are in a declared unit (`unit`): raw `counts` of the FOG model
/// (K in output units per deg/h, ~645 bit*h/deg for the paper's triad), or a physical rate
/// deg/h, deg/s or rad/s (K then ~1, 1/3600 or 4.85e-6 per deg/h). Samples that are increments
/// over their interval (`increments`) are divided by the sample interval first. IMU logs in
/// physical units become deg/h; PSINS angle increments (rad) are deg/h rates.
#pragma once

#include <filesystem>
#include <string>

#include "fogcal/io/axes_map.hpp"
#include "fogcal/io/delimited_csv.hpp"
#include "fogcal/io/imu_log.hpp"
#include "fogcal/io/log_format.hpp"
#include "fogcal/io/samples.hpp"
#include "fogcal/io/static_segments.hpp"
#include "fogcal/model/static_positions.hpp"

namespace fogcal {

enum class StaticDataKind { positions_csv, samples_csv, imu_log };

/// Static data and the unit of their outputs.
struct StaticData {
  StaticPositions positions;
  GyroUnit unit = GyroUnit::counts;
  std::string source;
};

struct StaticDataOptions {
  StaticSegmentOptions segments;  ///< detector settings for unlabelled samples
  int min_positions = 9;          ///< fewer positions are refused
  /// The unit of the gyro outputs of a positions or samples CSV (IMU logs state their own).
  GyroUnit unit = GyroUnit::counts;
  /// Samples CSV: each gyro value is the increment over its sample interval, not a rate.
  /// Delimited CSV: every sensor column is an increment.
  bool increments = false;
  /// auto: `csv` when `csv` gives a layout, else detect_format (io/log_format.hpp)
  LogFormat format = LogFormat::automatic;
  /// Delimited CSV: the accelerometer unit (its columns only check the units at rest).
  AccelUnit accel_unit = AccelUnit::mps2;
  /// Delimited CSV: the layout; its unit fields are ignored, the ones above apply.
  DelimitedCsvOptions csv;
  /// The file's body axes onto fogcal's (io/axes_map.hpp), applied to the position means of
  /// every format (the segment detector is invariant under it); identity by default.
  AxesMap axes;
  void validate() const;  ///< OptionError naming the field
  /// `csv` with the units above.
  DelimitedCsvOptions delimited() const;
};

/// The kind of a file's format (detect_format, io/log_format.hpp).
StaticDataKind detect_static_data_kind(const std::filesystem::path& path);

StaticData load_static_data(const std::filesystem::path& path,
                            const StaticDataOptions& options = {});

}  // namespace fogcal
