/// @file
/// The input of an Allan analysis (`fogcal allan`): a static IMU log turned into one uniformly
/// sampled rate series per sensor axis, in the unit the noise figures are stated in.
///
/// Sources: every IMU log format of io/imu_reader.hpp (read as a stream; the delimited CSV of
/// io/delimited_csv.hpp among them) and the samples CSV of io/samples_csv.hpp (read whole by
/// its reader; `t,Ngx,Ngy,Ngz[,ax,ay,az]`, gyro in the declared `gyro_unit`).
///
/// Rates (sample k with the log's nominal interval dt):
///   gyro   w_k = gyro_model_rate(header, g_k, dt) (io/imu_log.hpp): deg/h for physical units
///          (deg/h, deg/s, rad/s, rad increments), output units for raw `counts`. With a
///          coefficient set, w_k = compensate(c, w_k) (model/fog_model.hpp, E^-1 (K^-1 N - w0)),
///          which turns counts into deg/h. Raw counts without coefficients stay in output
///          units: then N, B, ... are in output units too (deg/h figures need K).
///   accel  a_k = accel_increment_mps(header, a_k, dt) / dt, m/s^2.
/// A sample is the mean rate over its interval, as the Allan estimator (noise/allan.hpp)
/// expects; increments are divided by the nominal interval.
///
/// Checks (InputError naming the file and the place): every time step within
/// `max_step_deviation` of dt (the readers allow +-50 %; the Allan deviation needs a uniform
/// series, so a gap is refused here with the sample index and its time), every converted sample
/// finite (sample index and time). The readers' own errors (file:line) pass through.
///
/// Memory: one double per sample per axis read (the axes analysed, plus the gyro axes the
/// static check needs); the vectors are reserved from the file size (binary: exact; text: its
/// line count, an upper bound whose untouched tail is never paged in), so they never
/// reallocate. The samples CSV reader holds the whole file (t, 3 gyro, 3 accel doubles and a
/// copy while it builds its matrices) until it has been converted.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fogcal/core/enum_names.hpp"
#include "fogcal/io/axes_map.hpp"
#include "fogcal/io/delimited_csv.hpp"
#include "fogcal/io/log_format.hpp"
#include "fogcal/model/coefficients.hpp"

namespace fogcal {

/// The six sensor axes, gyro first (index = position in AllanInput::rate).
enum class AllanAxis : int { gx = 0, gy, gz, ax, ay, az };
inline constexpr int kAllanAxes = 6;
inline constexpr EnumTable<AllanAxis, 6> kAllanAxisNames{{{AllanAxis::gx, "gx"},
                                                          {AllanAxis::gy, "gy"},
                                                          {AllanAxis::gz, "gz"},
                                                          {AllanAxis::ax, "ax"},
                                                          {AllanAxis::ay, "ay"},
                                                          {AllanAxis::az, "az"}}};
inline std::string_view to_string(AllanAxis a) {
  return enum_name(kAllanAxisNames, a);
}
inline bool is_gyro(AllanAxis a) {
  return static_cast<int>(a) < 3;
}

struct AllanInputOptions {
  /// auto: `csv` when `csv` gives a layout, else detect_format (io/log_format.hpp); any
  /// format with samples (not a positions CSV).
  LogFormat format = LogFormat::automatic;
  /// Samples CSV and delimited CSV: the unit of the gyro columns (IMU logs state their own);
  /// physical units give deg/h series without coefficients.
  GyroUnit gyro_unit = GyroUnit::counts;
  /// Samples CSV: gyro values are increments; delimited CSV: every sensor column is.
  bool increments = false;
  /// Samples CSV and delimited CSV: the unit of the accelerometer columns.
  AccelUnit accel_unit = AccelUnit::mps2;
  /// Delimited CSV: the layout; its unit fields are ignored, the ones above apply.
  DelimitedCsvOptions csv;
  /// The file's body axes onto fogcal's (io/axes_map.hpp), applied to both triads of every
  /// sample before the coefficients (which are in fogcal's frame).
  AxesMap axes_map;
  /// Compensates the gyro outputs with the FOG model (see the file comment).
  std::optional<Coefficients> coefficients;
  std::string coefficients_source;  ///< the coefficients file, for the report
  /// Axes to analyse; accelerometer axes of a log without accelerometers are skipped unless
  /// `axes_explicit` (then an error).
  std::array<bool, kAllanAxes> axes = {true, true, true, true, true, true};
  bool axes_explicit = false;
  /// Only the samples whose interval lies in [start_s, end_s] (the log's time stamps, s).
  double start_s = -std::numeric_limits<double>::infinity();
  double end_s = std::numeric_limits<double>::infinity();
  /// Largest relative deviation of a time step from the nominal interval.
  double max_step_deviation = 0.01;

  /// OptionError naming the field ("allan.format", "allan.start_s", ...).
  void validate() const;
};

struct AllanInput {
  std::string source;  ///< the file
  std::string format;  ///< the format read (a name of kLogFormatNames)
  std::size_t samples = 0;
  double dt_s = 0.0;
  double t_begin_s = 0.0;  ///< start of the first sample's interval (log time)
  double duration_s = 0.0;
  bool gyro_dph = true;  ///< false: gyro rates in output units (raw counts, no coefficients)
  bool has_accel = false;
  bool compensated = false;  ///< coefficients applied
  std::string coefficients_source;
  std::string raw_gyro_unit;                ///< the log's own gyro unit
  std::array<bool, kAllanAxes> analysed{};  ///< axes to analyse
  /// Rate series per axis (gyro deg/h or output units, accel m/s^2); empty when not read.
  std::array<std::vector<double>, kAllanAxes> rate;
  std::vector<std::string> notes;  ///< plain-language remarks for the report

  /// Time (log time stamps, s) of the start of sample k's interval.
  double time_of(std::size_t k) const { return t_begin_s + static_cast<double>(k) * dt_s; }
  /// Gyro unit of the series: "deg/h" or "output units".
  std::string_view gyro_unit() const { return gyro_dph ? "deg/h" : "output units"; }
  /// One line: file, samples, interval, duration, start, format and gyro units.
  std::string summary() const;
};

/// Axes named in a comma-separated list ("gx,gy,az"); OptionError naming `--axes` otherwise.
std::array<bool, kAllanAxes> parse_allan_axes(std::string_view list);

/// Reads a log (see the file comment). InputError for files that cannot be used, OptionError
/// for bad options. Progress: the fraction of the log read.
AllanInput read_allan_input(const std::filesystem::path& path, const AllanInputOptions& options,
                            const std::function<void(double)>& progress = {});

}  // namespace fogcal
