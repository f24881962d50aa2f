// The input flags every command that reads a log takes (calibrate, recalibrate, inspect, allan,
// navigate): --format and how a log that does not state its layout or units is read
// (io/delimited_csv.hpp, io/samples_csv.hpp). One set, one help text, bound once here.
#pragma once

#include <CLI/CLI.hpp>

#include "fogcal/io/allan_input.hpp"
#include "fogcal/io/delimited_csv.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/io/log_format.hpp"
#include "fogcal/io/static_data.hpp"

namespace fogcal::cli {

struct InputFlags {
  LogFormat format = LogFormat::automatic;
  GyroUnit gyro_unit = GyroUnit::counts;
  AccelUnit accel_unit = AccelUnit::mps2;
  bool increments = false;
  DelimitedCsvOptions csv;  ///< the layout flags (its unit fields are set by delimited())
  double max_gap_s = 0.0;   ///< --max-gap of the static commands; 0: the io default
  std::string axes_map;     ///< --axes-map, empty: identity

  /// Registers --max-gap (a longer time step splits a dwell) for the commands that cut a log
  /// into dwells (calibrate, recalibrate, inspect); navigate's own --max-gap differs.
  void add_max_gap(CLI::App& app);

  /// Registers --format, --columns, --delimiter, --skip-rows, --time-unit, --rate,
  /// --gyro-unit, --accel-unit, --increments.
  void add(CLI::App& app);
  /// Registers --axes-map (every command that reads a log: calibrate, recalibrate, inspect,
  /// allan, navigate).
  void add_axes_map(CLI::App& app);
  /// The parsed --axes-map (identity when not given); OptionError naming it.
  AxesMap axes() const;
  /// The delimited layout with the units.
  DelimitedCsvOptions delimited() const;
  ImuSamplesOptions imu_samples() const;
  /// Sets the input fields of `o` (the rest, e.g. the segment detector, stays).
  void apply(StaticDataOptions& o) const;
  void apply(AllanInputOptions& o) const;
};

}  // namespace fogcal::cli
