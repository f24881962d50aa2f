#include "input_flags.hpp"

#include <string>

#include <fmt/format.h>

#include "cli_options.hpp"

namespace fogcal::cli {

void InputFlags::add(CLI::App& app) {
  add_enum(app, "--format", format, kLogFormatNames,
           "Input format (auto: by extension and first line; docs/formats.md)");
  app.add_option("--columns", csv.columns,
                 "csv: column map in file order, e.g. t,gx,gy,gz,ax,ay,az ('-' skips a column; "
                 "also temp, position); needed for a file without header (default: from its "
                 "header names)");
  add_enum(app, "--delimiter", csv.delimiter, kCsvDelimiterNames,
           "csv: field delimiter (auto: ';' ',' or tab as found in the first line, else spaces)");
  app.add_option("--skip-rows", csv.skip_rows, "csv: lines to drop before the header / data")
      ->capture_default_str();
  app.add_option_function<std::string>(
         "--time-unit",
         [this](const std::string& s) {
           csv.time_unit = parse_enum(kTimeUnitNames, s, "--time-unit");
         },
         "csv: unit of the time column (default s, checked for plausibility)")
      ->check(CLI::IsMember(enum_names(kTimeUnitNames)));
  app.add_option("--rate", csv.rate_hz, "csv without a time column: the sample rate, Hz");
  add_enum(app, "--gyro-unit", gyro_unit, kGyroUnitNames,
           "Samples/positions CSV and csv: unit of the gyro columns (counts: raw outputs, K in "
           "output units per deg/h); IMU logs state their own");
  add_enum(app, "--accel-unit", accel_unit, kAccelUnitNames,
           "Samples CSV and csv: unit of the accelerometer columns (m/s^2 or g; m/s with "
           "--increments for csv); IMU logs state their own");
  app.add_flag("--increments", increments,
               "Samples CSV: each gyro value is the increment over its sample interval; csv: "
               "every sensor column is (gyro counts or rad, accelerometer m/s)");
}

void InputFlags::add_axes_map(CLI::App& app) {
  app.add_option("--axes-map", axes_map,
                 "The file's body axes onto fogcal's Right-Forward-Up, e.g. y,x,-z (fogcal's x = "
                 "the file's y, y = x, z = -z: from Forward-Right-Down); gyro and accelerometer "
                 "alike; a mirror (determinant -1) is refused");
}

AxesMap InputFlags::axes() const {
  return axes_map.empty() ? AxesMap{} : parse_axes_map(axes_map, "axes_map");
}

DelimitedCsvOptions InputFlags::delimited() const {
  return with_units(csv, gyro_unit, accel_unit, increments);
}

ImuSamplesOptions InputFlags::imu_samples() const {
  ImuSamplesOptions o;
  o.format = format;
  o.gyro_unit = gyro_unit;
  o.accel_unit = accel_unit;
  o.increments = increments;
  o.csv = csv;
  o.axes = axes();
  return o;
}

void InputFlags::add_max_gap(CLI::App& app) {
  app.add_option("--max-gap", max_gap_s,
                 fmt::format("Longest time step inside a dwell, s; a longer one splits the dwell "
                             "(default 0: {:g} sample intervals)",
                             kDefaultMaxGapIntervals))
      ->capture_default_str();
}

void InputFlags::apply(StaticDataOptions& o) const {
  o.segments.max_gap_s = max_gap_s;
  o.format = format;
  o.unit = gyro_unit;
  o.accel_unit = accel_unit;
  o.increments = increments;
  o.csv = csv;
  o.axes = axes();
}

void InputFlags::apply(AllanInputOptions& o) const {
  o.format = format;
  o.gyro_unit = gyro_unit;
  o.accel_unit = accel_unit;
  o.increments = increments;
  o.csv = csv;
  o.axes_map = axes();
}

}  // namespace fogcal::cli
