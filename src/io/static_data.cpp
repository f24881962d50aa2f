#include "fogcal/io/static_data.hpp"

#include <fstream>
#include <string>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/io/positions_csv.hpp"
#include "fogcal/io/samples_csv.hpp"
#include "io/detail/line_scanner.hpp"

namespace fogcal {

void StaticDataOptions::validate() const {
  segments.validate();
  if (min_positions < 1) throw_option_error("min_positions", "must be at least 1");
  delimited().validate();  // 'rad' is refused once the format is known (load_static_data)
}

DelimitedCsvOptions StaticDataOptions::delimited() const {
  return with_units(csv, unit, accel_unit, increments);
}

StaticDataKind detect_static_data_kind(const std::filesystem::path& path) {
  switch (log_format_info(detect_format(path)).content) {
    case LogContent::positions:
      return StaticDataKind::positions_csv;
    case LogContent::samples:
      return StaticDataKind::samples_csv;
    case LogContent::stream:
      break;
  }
  return StaticDataKind::imu_log;
}

namespace {

// An IMU log as gyro samples: rates in deg/h for physical units, output units for counts.
SampleLog samples_of(const RawImuLog& imu, GyroUnit& unit) {
  SampleLog s;
  s.source = imu.source;
  s.t_s = imu.t_s;
  const auto n = static_cast<Eigen::Index>(imu.size());
  s.N.resize(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double T =
        k > 0 ? imu.t_s[static_cast<std::size_t>(k)] - imu.t_s[static_cast<std::size_t>(k - 1)]
              : imu.dt_s;
    s.N.row(k) = gyro_model_rate(imu, imu.gyro.col(k), T).transpose();
  }
  unit = imu.gyro_unit == GyroUnit::counts ? GyroUnit::counts : GyroUnit::dph;
  return s;
}

}  // namespace

StaticData load_static_data(const std::filesystem::path& path, const StaticDataOptions& o) {
  o.validate();
  StaticData d;
  d.source = path.string();
  d.unit = o.unit;
  const LogFormat format = resolve_format(path, o.format, o.csv.layout_given());
  if (format != LogFormat::csv && o.unit == GyroUnit::rad) {
    throw_option_error("gyro_unit",
                       "static data are rates or counts: counts | deg/h | deg/s | "
                       "rad/s (angle increments: give --increments with counts)");
  }
  switch (log_format_info(format).content) {
    case LogContent::positions:
      if (o.increments) throw_option_error("increments", "a positions CSV holds mean rates");
      d.positions = read_positions_csv(path);
      break;
    case LogContent::samples: {
      SampleLog s = read_samples_csv(path);
      if (o.increments) s.N *= samples_rate_factor(true, nominal_interval(s.t_s, s.source));
      d.positions = positions_from_samples(s, o.segments);
      break;
    }
    case LogContent::stream: {
      GyroUnit unit = GyroUnit::counts;
      if (format == LogFormat::csv) {
        DelimitedLog log = read_delimited_csv(path, o.delimited());
        SampleLog s = samples_of(log.log, unit);
        s.position = std::move(log.labels);
        d.positions = positions_from_samples(s, o.segments);
        d.unit = unit;
        break;
      }
      const RawImuLog imu = read_imu_log(path, format);
      d.positions = positions_from_samples(samples_of(imu, unit), o.segments);
      if (o.unit != GyroUnit::counts && o.unit != unit) {
        throw_option_error("gyro_unit",
                           fmt::format("'{}' states its own unit ({}, read as {}); do not declare "
                                       "{}",
                                       path.string(), to_string(imu.gyro_unit), to_string(unit),
                                       to_string(o.unit)));
      }
      d.unit = unit;
      d.positions.site = imu.pos0;
      break;
    }
  }
  if (!o.axes.identity()) {
    if (d.positions.attitudes) {
      throw_option_error("axes_map",
                         fmt::format("'{}' states the attitudes of its positions in its own body "
                                     "frame: the axes map does not apply to them",
                                     path.string()));
    }
    o.axes.apply_rows(d.positions.N);
  }
  if (d.positions.size() < o.min_positions) {
    throw_input_error(path.string(), 0,
                      fmt::format("{} static position(s) found; at least {} are needed",
                                  d.positions.size(), o.min_positions));
  }
  return d;
}

}  // namespace fogcal
