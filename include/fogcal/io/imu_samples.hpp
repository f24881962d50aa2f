/// @file
/// A raw IMU log in memory for calibration (`fogcal calibrate`, calib/imu_calibration.hpp): per
/// sample the gyro output as a rate in the FOG model's input units and the accelerometer output
/// as a specific force in m/s^2, whatever the file's format.
///
/// Sources: the samples CSV (io/samples_csv.hpp, `t,Ngx,Ngy,Ngz[,ax,ay,az][,position]`, gyro in
/// a declared unit, accelerometers in m/s^2 or g), a delimited CSV (io/delimited_csv.hpp, units
/// declared, position labels kept) and every IMU log of io/imu_reader.hpp (fogcal IMU CSV,
/// PSINS text, PSINS binary float32/float64, FRD increments), whose headers state their units.
/// A positions CSV holds no samples and is refused.
///
/// Conversions of sample k with the nominal interval dt:
///   gyro   gyro_model_rate(header, g_k, dt) (io/imu_log.hpp): output units for raw counts,
///          deg/h for physical units (angle increments are divided by dt);
///   accel  accel_increment_mps(header, a_k, dt) / dt, m/s^2 (g times 9.80665, increments / dt).
/// The nominal interval is the mean of the time steps within +-25 % of the median step (gaps
/// excluded). It is exact for uniformly sampled logs whatever the rounding of the stamps (a
/// samples CSV carries 10 significant digits, a float32 PSINS log about 7), and it matters: the
/// transitions are integrated with it, and 1e-6 relative is 0.3 arcsec over a 90 deg turn.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/geo/geodetic.hpp"
#include "fogcal/io/axes_map.hpp"
#include "fogcal/io/delimited_csv.hpp"
#include "fogcal/io/imu_log.hpp"
#include "fogcal/io/log_format.hpp"
#include "fogcal/io/samples.hpp"
#include "fogcal/model/static_positions.hpp"

namespace fogcal {

struct ImuSamplesOptions {
  /// auto: `csv` when `csv` gives a layout, else detect_format (io/log_format.hpp)
  LogFormat format = LogFormat::automatic;
  /// Samples CSV and delimited CSV: the unit of the gyro columns (IMU logs state their own).
  GyroUnit gyro_unit = GyroUnit::counts;
  /// Samples CSV: each gyro value is the increment over its sample interval, not a rate.
  /// Delimited CSV: every sensor column is an increment (gyro counts|rad, accel m/s).
  bool increments = false;
  /// Samples CSV: the unit of the ax,ay,az columns, m/s^2 or g (IMU logs state their own).
  AccelUnit accel_unit = AccelUnit::mps2;
  /// Delimited CSV: the layout (columns, delimiter, rows, time); its unit fields are ignored,
  /// the three above apply (delimited()).
  DelimitedCsvOptions csv;
  /// The file's body axes onto fogcal's (io/axes_map.hpp), applied to both triads of every
  /// format after reading; identity by default.
  AxesMap axes;
  void validate() const;  ///< OptionError naming the field
  /// `csv` with the units above.
  DelimitedCsvOptions delimited() const;
};

struct ImuSamples {
  std::string source;  ///< file name, for messages
  std::string format;  ///< the format's name (kLogFormatNames)
  std::vector<double> t_s;
  OutputMatrix gyro;   ///< n x 3, the FOG model's input units (see gyro_unit)
  OutputMatrix accel;  ///< n x 3, m/s^2; 0 rows when the log has no accelerometer data
  std::optional<std::vector<std::string>> labels;  ///< position label per sample (samples CSV)
  /// Temperature per sample, deg C, when the log has a `temp` column (delimited CSV).
  std::optional<std::vector<double>> temp_c;
  GyroUnit gyro_unit = GyroUnit::counts;  ///< counts (raw outputs) or deg/h
  double dt_s = 0.0;                      ///< nominal sample interval
  std::optional<Geodetic> site;           ///< from the log header when it has one

  std::size_t size() const { return t_s.size(); }
  bool has_accel() const { return accel.rows() > 0 && accel.rows() == gyro.rows(); }
};

/// The nominal interval of a series of time stamps (see the file comment); InputError naming
/// `source` for fewer than 2 stamps or a non-positive median step.
double nominal_interval(const std::vector<double>& t_s, std::string_view source);

/// The usual time-unit mistake, caught from the first stamps (up to 4096; fewer than 100: not
/// judged): when no unit was declared (`declared` unset), a median step of 1 s or more (times
/// in ms? give --time-unit) or under 1 us (over 1 MHz) is refused, InputError naming `source`.
/// A declared unit is believed. Every reader of timed rows goes through it (samples CSV,
/// delimited CSV), so the message is the same whatever the format.
void check_time_step(const std::vector<double>& t_s, std::optional<TimeUnit> declared,
                     std::string_view source);

/// A stretch of missing rows: a time step longer than 1.5 nominal intervals.
struct TimeGap {
  std::size_t index = 0;    ///< the sample after the gap
  double t_s = 0.0;         ///< time of the sample before it, s from the start of the log
  double step_s = 0.0;      ///< the time step across it
  std::size_t missing = 0;  ///< rows missing: round(step / dt) - 1, at least 1
};

/// The gaps of a series of time stamps sampled every dt_s, in time order.
std::vector<TimeGap> find_time_gaps(const std::vector<double>& t_s, double dt_s);
/// One sentence on the gaps ("the log misses N rows in G gaps ..., the first at t = ...");
/// empty when there are none.
std::string describe_time_gaps(const std::vector<TimeGap>& gaps);

/// The factor that turns a samples CSV's gyro column into rates: 1 / dt_s (the nominal interval)
/// for increments, each over one nominal interval, the row after a gap too (dividing by the
/// actual time step would shrink that row); 1 for rates.
inline double samples_rate_factor(bool increments, double dt_s) {
  return increments ? 1.0 / dt_s : 1.0;
}

/// The default of every --max-gap: a time step longer than this many nominal sample intervals
/// splits a dwell (static commands) or stops navigation.
inline constexpr double kDefaultMaxGapIntervals = 5.0;
/// max_gap_s when set (> 0), else kDefaultMaxGapIntervals sample intervals dt_s.
inline double max_gap_or_default(double max_gap_s, double dt_s) {
  return max_gap_s > 0.0 ? max_gap_s : kDefaultMaxGapIntervals * dt_s;
}
/// Where the rows [begin, end) of t_s split at time steps longer than max_gap_s: the row after
/// each such step, in order (empty: no split).
std::vector<std::size_t> gap_cuts(const std::vector<double>& t_s, std::size_t begin,
                                  std::size_t end, double max_gap_s);
/// The warning for the dwell `label`, whose first row is `first`, split at `cuts` (gap_cuts)
/// into label.1 .. label.n: its start, each gap's length and time, the pieces.
std::string describe_gap_split(const std::vector<double>& t_s, const std::string& label,
                               std::size_t first, const std::vector<std::size_t>& cuts,
                               double max_gap_s);

/// A samples CSV log in the units `options` declare (taken by value: its arrays are moved).
ImuSamples imu_samples_from_log(SampleLog log, const ImuSamplesOptions& options);
/// An IMU log in the units its header states.
ImuSamples imu_samples_from_log(const RawImuLog& log);
/// Reads any supported log (InputError naming the file for an unreadable file, a positions
/// CSV, or non-finite values; the readers' own errors pass through).
ImuSamples load_imu_samples(const std::filesystem::path& path, const ImuSamplesOptions& options);

}  // namespace fogcal
