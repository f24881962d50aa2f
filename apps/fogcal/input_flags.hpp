// The input flags every command that reads a log takes (calibrate, recalibrate, inspect, allan,
// navigate): --format and how a log that does not state its layout or units is read
// (io/delimited_csv.hpp, io/samples_csv.hpp). One set, one help text, bound once here.
#pragma once

#include <CLI/CLI.hpp>

#include "fogcal/io/delimited_csv.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/io/log_format.hpp"
#include "fogcal/io/static_data.hpp"
#include "fogcal/report/allan_input.hpp"

namespace fogcal::cli {

struct InputFlags {
  LogFormat format = LogFormat::automatic;
  GyroUnit gyro_unit = GyroUnit::counts;
  AccelUnit accel_unit = AccelUnit::mps2;
  bool increments = false;
  DelimitedCsvOptions csv;  ///< the layout flags (its unit fields are set by delimited())
  std::string axes_map;     ///< --axes-map, empty: identity

  /// Registers --format, --columns, --delimiter, --skip-rows, --time-unit, --rate,
  /// --gyro-unit, --accel-unit, --increments.
  void add(CLI::App& app);
  /// Registers --axes-map (commands whose reading applies it: calibrate, recalibrate, inspect).
  void add_axes_map(CLI::App& app);
  /// The delimited layout with the units.
  DelimitedCsvOptions delimited() const;
  ImuSamplesOptions imu_samples() const;
  /// Sets the input fields of `o` (the rest, e.g. the segment detector, stays).
  void apply(StaticDataOptions& o) const;
  void apply(report::AllanInputOptions& o) const;
};

}  // namespace fogcal::cli
