#include "fogcal/io/imu_samples.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/samples_csv.hpp"

namespace fogcal {

namespace {

constexpr double kStepTolerance = 0.25;

// The conversions of io/imu_log.hpp are one factor per unit: evaluate it once.
double gyro_factor(const ImuHeader& h, double dt) {
  return gyro_model_rate(h, Eigen::Vector3d::Ones(), dt)[0];
}
double accel_factor(const ImuHeader& h, double dt) {
  return accel_increment_mps(h, Eigen::Vector3d::Ones(), dt)[0] / dt;
}

void check_finite(const ImuSamples& s) {
  if (s.gyro.allFinite() && (!s.has_accel() || s.accel.allFinite())) return;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    const bool ok = s.gyro.row(r).allFinite() && (!s.has_accel() || s.accel.row(r).allFinite());
    if (!ok) {
      throw_input_error(
          s.source, 0,
          fmt::format("sample {} (t = {:.10g} s) is not finite after conversion", k + 1, s.t_s[k]));
    }
  }
}

void check_samples_csv_units(const ImuSamplesOptions& o) {
  if (o.gyro_unit == GyroUnit::rad) {
    throw_option_error("gyro_unit",
                       "a samples CSV holds rates (counts | deg/h | deg/s | rad/s); angle "
                       "increments: give increments with the rate's unit");
  }
  if (o.accel_unit == AccelUnit::mps) {
    throw_option_error("accel_unit", "a samples CSV holds specific force: m/s^2 | g");
  }
}

}  // namespace

void ImuSamplesOptions::validate() const {
  delimited().validate();
  if (format != LogFormat::automatic && format != LogFormat::csv) check_samples_csv_units(*this);
}

DelimitedCsvOptions ImuSamplesOptions::delimited() const {
  return with_units(csv, gyro_unit, accel_unit, increments);
}

double nominal_interval(const std::vector<double>& t, std::string_view source) {
  if (t.size() < 2) throw_input_error(source, 0, "fewer than 2 samples");
  std::vector<double> steps(t.size() - 1);
  for (std::size_t k = 1; k < t.size(); ++k) steps[k - 1] = t[k] - t[k - 1];
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                   sorted.end());
  const double median = sorted[sorted.size() / 2];
  if (!(median > 0.0)) throw_input_error(source, 0, "the time stamps do not increase");
  // Sum of the regular steps: they telescope within each run, so rounding does not accumulate.
  double sum = 0.0;
  std::size_t n = 0;
  for (const double s : steps) {
    if (std::abs(s - median) <= kStepTolerance * median) {
      sum += s;
      ++n;
    }
  }
  return sum / static_cast<double>(n);
}

void check_time_step(const std::vector<double>& t, std::optional<TimeUnit> declared,
                     std::string_view source) {
  constexpr std::size_t kFirst = 4096, kMinRows = 100;
  if (declared || t.size() < kMinRows) return;
  const std::size_t n = std::min(t.size(), kFirst);
  const double dt = nominal_interval(
      std::vector<double>(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n)), source);
  if (dt >= 1.0) {
    throw_input_error(
        source, 0,
        fmt::format("the time steps of the first {} samples are {:.6g} s: an IMU log samples "
                    "faster; are the times in ms (--time-unit ms, or us/ns)? (--time-unit s if "
                    "they really are seconds)",
                    n, dt));
  }
  if (dt < 1e-6) {
    throw_input_error(source, 0,
                      fmt::format("the time steps of the first {} samples are {:.6g} s (over "
                                  "1 MHz): give the unit of the times (--time-unit ms, us or ns)",
                                  n, dt));
  }
}

std::vector<TimeGap> find_time_gaps(const std::vector<double>& t, double dt_s) {
  std::vector<TimeGap> gaps;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double step = t[k] - t[k - 1];
    if (!(step > 1.5 * dt_s)) continue;
    const auto rows = static_cast<std::size_t>(std::max(2.0, std::round(step / dt_s)));
    gaps.push_back({k, t[k - 1] - t.front(), step, rows - 1});
  }
  return gaps;
}

std::string describe_time_gaps(const std::vector<TimeGap>& gaps) {
  if (gaps.empty()) return {};
  std::size_t missing = 0;
  for (const TimeGap& g : gaps) missing += g.missing;
  return fmt::format(
      "the log misses {} row(s) in {} gap(s) (time steps longer than 1.5 sample intervals), the "
      "first {:.6g} s long after t = {:.10g} s (sample {})",
      missing, gaps.size(), gaps.front().step_s, gaps.front().t_s, gaps.front().index + 1);
}

std::vector<std::size_t> gap_cuts(const std::vector<double>& t, std::size_t begin, std::size_t end,
                                  double max_gap_s) {
  std::vector<std::size_t> cuts;
  for (std::size_t i = begin + 1; i < end; ++i) {
    if (t[i] - t[i - 1] > max_gap_s) cuts.push_back(i);
  }
  return cuts;
}

std::string describe_gap_split(const std::vector<double>& t, const std::string& label,
                               std::size_t first, const std::vector<std::size_t>& cuts,
                               double max_gap_s) {
  std::string where;
  for (const std::size_t i : cuts) {
    where += fmt::format("{}{:.3g} s at t = {:.6g} s", where.empty() ? "" : ", ", t[i] - t[i - 1],
                         t[i - 1] - t.front());
  }
  return fmt::format(
      "dwell {} (t = {:.6g} s) has {} gap(s) longer than --max-gap {:.3g} s ({}): split into "
      "{}.1 .. {}.{}, each used on its own when long enough",
      label, t[first] - t.front(), cuts.size(), max_gap_s, where, label, label, cuts.size() + 1);
}

ImuSamples imu_samples_from_log(SampleLog log, const ImuSamplesOptions& o) {
  check_samples_csv_units(o);
  ImuSamples s;
  s.source = log.source;
  s.format = std::string(enum_name(kLogFormatNames, LogFormat::samples_csv));
  s.dt_s = nominal_interval(log.t_s, log.source);
  s.t_s = std::move(log.t_s);
  s.labels = std::move(log.position);
  ImuHeader h;
  h.source = log.source;
  h.kind = ImuKind::rate;
  h.gyro_unit = o.gyro_unit;
  h.accel_unit = o.accel_unit;
  h.dt_s = s.dt_s;
  s.gyro_unit = o.gyro_unit == GyroUnit::counts ? GyroUnit::counts : GyroUnit::dph;
  const double per_sample = samples_rate_factor(o.increments, s.dt_s);
  s.gyro = std::move(log.N);
  s.gyro *= per_sample * gyro_factor(h, s.dt_s);
  if (log.accel) {
    s.accel = std::move(*log.accel);
    s.accel *= accel_factor(h, s.dt_s);
  }
  check_finite(s);
  return s;
}

ImuSamples imu_samples_from_log(const RawImuLog& log) {
  log.validate();
  ImuSamples s;
  s.source = log.source;
  s.t_s = log.t_s;
  s.dt_s = nominal_interval(log.t_s, log.source);
  s.site = log.pos0;
  s.gyro_unit = log.gyro_unit == GyroUnit::counts ? GyroUnit::counts : GyroUnit::dph;
  s.gyro = log.gyro.transpose() * gyro_factor(log, s.dt_s);
  if (log.has_accel) s.accel = log.accel.transpose() * accel_factor(log, s.dt_s);
  check_finite(s);
  return s;
}

ImuSamples load_imu_samples(const std::filesystem::path& path, const ImuSamplesOptions& o) {
  o.validate();
  const LogFormat format = resolve_format(path, o.format, o.csv.layout_given());
  ImuSamples s;
  switch (log_format_info(format).content) {
    case LogContent::positions:
      throw_input_error(path.string(), 1,
                        "a positions CSV holds position means, not samples: calibration "
                        "integrates the rotations between dwells and needs the raw log (a "
                        "samples CSV t,Ngx,Ngy,Ngz,ax,ay,az or an IMU log); `fogcal "
                        "recalibrate` takes position means");
    case LogContent::samples:
      s = imu_samples_from_log(read_samples_csv(path), o);
      break;
    case LogContent::stream:
      if (format == LogFormat::csv) {
        DelimitedLog d = read_delimited_csv(path, o.delimited());
        s = imu_samples_from_log(d.log);
        s.labels = std::move(d.labels);
        s.temp_c = std::move(d.temp_c);
      } else {
        s = imu_samples_from_log(read_imu_log(path, format));
      }
      break;
  }
  s.format = std::string(to_string(format));
  o.axes.apply_rows(s.gyro);
  if (s.has_accel()) o.axes.apply_rows(s.accel);
  return s;
}

}  // namespace fogcal
