#include "fogcal/io/allan_input.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/input_file.hpp"
#include "fogcal/io/imu_log.hpp"
#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/samples_csv.hpp"
#include "fogcal/model/fog_model.hpp"

namespace fogcal {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kOutputUnitsNote =
    "gyro outputs are raw counts and no --coefficients were given: the gyro Allan deviation and "
    "its N, B, K are in output units (per sample rate), not deg/h; deg/h figures need the scale "
    "factors (--coefficients C.json)";

// An upper bound of the number of samples, to reserve the series once: exact for the binary
// formats (records of 7 values), the line count for text (header and comment lines included).
std::size_t sample_bound(const fs::path& path, ImuFormat format) {
  std::error_code ec;
  const auto size = static_cast<std::size_t>(fs::file_size(path, ec));
  if (ec) return 0;
  if (format == ImuFormat::psins_bin32) return size / 28;
  if (format == ImuFormat::psins_bin64) return size / 56;
  std::ifstream in(path, std::ios::binary);
  std::size_t lines = 1;
  std::vector<char> buf(std::size_t{1} << 20);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    lines += static_cast<std::size_t>(std::count(buf.data(), buf.data() + got, '\n'));
  }
  return lines;
}

// Collects converted samples into the per-axis series, with the time-window selection, the
// uniform-step check and the finiteness check.
class SeriesBuilder {
 public:
  SeriesBuilder(AllanInput& in, const AllanInputOptions& o, std::array<bool, kAllanAxes> keep)
      : in_(in), o_(o), keep_(keep) {}

  void reserve(std::size_t n) {
    for (int a = 0; a < kAllanAxes; ++a) {
      if (keep_[static_cast<std::size_t>(a)]) in_.rate[static_cast<std::size_t>(a)].reserve(n);
    }
  }

  // Sample with end-of-interval time stamp t (the `index`-th of the file, 0-based).
  void add(std::size_t index, double t, const Eigen::Vector3d& w, const Eigen::Vector3d& acc) {
    const double dt = in_.dt_s;
    const double t_begin = t - dt;
    // The interval must lie inside [start_s, end_s] (half a sample of tolerance for rounding).
    if (t_begin < o_.start_s - 0.5 * dt || t > o_.end_s + 0.5 * dt) return;
    if (in_.samples == 0) {
      in_.t_begin_s = t_begin;
    } else {
      const double step = t - prev_t_;
      if (!(std::abs(step - dt) <= o_.max_step_deviation * dt)) {
        throw_input_error(
            in_.source, 0,
            fmt::format("sample {} (t = {:.10g} s): time step {:.6g} s from the previous sample "
                        "is not the sample interval {:.6g} s (+-{:g} %): the Allan deviation "
                        "needs a uniformly sampled series without gaps; analyse a uniform part "
                        "with --start/--end",
                        index + 1, t, step, dt, 100.0 * o_.max_step_deviation));
      }
    }
    prev_t_ = t;
    for (int a = 0; a < kAllanAxes; ++a) {
      const auto ai = static_cast<std::size_t>(a);
      if (!keep_[ai]) continue;
      const double v = a < 3 ? w[a] : acc[a - 3];
      if (!std::isfinite(v)) {
        throw_input_error(in_.source, 0,
                          fmt::format("sample {} (t = {:.10g} s): the {} rate is not finite ({})",
                                      index + 1, t, to_string(static_cast<AllanAxis>(a)), v));
      }
      in_.rate[ai].push_back(v);
    }
    ++in_.samples;
  }

 private:
  AllanInput& in_;
  const AllanInputOptions& o_;
  std::array<bool, kAllanAxes> keep_;
  double prev_t_ = 0.0;
};

// Which axes to read: the analysed ones and the gyro axes the static check looks at (the
// analysed gyro axes, or all three when only accelerometers are analysed).
std::array<bool, kAllanAxes> axes_to_read(const std::array<bool, kAllanAxes>& analysed) {
  std::array<bool, kAllanAxes> keep = analysed;
  if (!analysed[0] && !analysed[1] && !analysed[2]) keep[0] = keep[1] = keep[2] = true;
  return keep;
}

void select_axes(AllanInput& in, const AllanInputOptions& o) {
  in.analysed = o.axes;
  if (!in.has_accel) {
    for (int a = 3; a < kAllanAxes; ++a) {
      if (o.axes[static_cast<std::size_t>(a)] && o.axes_explicit) {
        throw_input_error(in.source, 0,
                          fmt::format("axis {} was asked for but the log has no accelerometer data",
                                      to_string(static_cast<AllanAxis>(a))));
      }
      in.analysed[static_cast<std::size_t>(a)] = false;
    }
  }
}

void read_samples(const fs::path& path, const AllanInputOptions& o, AllanInput& in) {
  SampleLog log = read_samples_csv(path);
  o.axes_map.apply_rows(log.N);
  if (log.accel) o.axes_map.apply_rows(*log.accel);
  in.source = log.source;
  in.format = std::string(to_string(LogFormat::samples_csv));
  if (o.gyro_unit == GyroUnit::rad || o.accel_unit == AccelUnit::mps) {
    throw_option_error(o.gyro_unit == GyroUnit::rad ? "--gyro-unit" : "--accel-unit",
                       "a samples CSV holds rates (increments: --increments with the rate's "
                       "unit)");
  }
  const bool counts = o.gyro_unit == GyroUnit::counts;
  in.raw_gyro_unit = counts ? "output units" : std::string(to_string(o.gyro_unit));
  if (o.increments) in.raw_gyro_unit += " increments";
  in.has_accel = log.accel.has_value();
  select_axes(in, o);
  // Nominal interval: the median time step (the uniform-step check then finds any gap).
  std::vector<double> steps;
  steps.reserve(log.size() - 1);
  for (std::size_t k = 1; k < log.size(); ++k) steps.push_back(log.t_s[k] - log.t_s[k - 1]);
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                   steps.end());
  in.dt_s = steps[steps.size() / 2];
  std::vector<double>().swap(steps);
  in.gyro_dph = !counts || o.coefficients.has_value();
  in.compensated = o.coefficients.has_value();
  // The declared units as a header: the conversions the IMU logs get.
  ImuHeader h;
  h.gyro_unit = o.gyro_unit;
  h.accel_unit = o.accel_unit;
  const double per_sample = o.increments ? 1.0 / in.dt_s : 1.0;
  SeriesBuilder b(in, o, axes_to_read(in.analysed));
  b.reserve(log.size());
  for (std::size_t k = 0; k < log.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    Eigen::Vector3d w =
        gyro_model_rate(h, Eigen::Vector3d(log.N.row(r).transpose()), in.dt_s) * per_sample;
    if (o.coefficients) w = compensate(*o.coefficients, w);
    const Eigen::Vector3d a =
        log.accel ? Eigen::Vector3d(accel_increment_mps(h, log.accel->row(r).transpose(), 1.0))
                  : Eigen::Vector3d::Zero();
    b.add(k, log.t_s[k], w, a);
  }
}

void read_imu(const fs::path& path, LogFormat format, const AllanInputOptions& o, AllanInput& in,
              const std::function<void(double)>& progress) {
  const std::unique_ptr<ImuReader> reader = map_axes(
      open_imu_reader(path, format, with_units(o.csv, o.gyro_unit, o.accel_unit, o.increments)),
      o.axes_map);
  const ImuHeader& h = reader->header();
  in.source = h.source;
  in.format = std::string(to_string(format));
  in.raw_gyro_unit = std::string(to_string(h.gyro_unit));
  if (h.kind == ImuKind::increment) in.raw_gyro_unit += " increments";
  in.has_accel = h.has_accel;
  in.dt_s = h.dt_s;
  select_axes(in, o);
  const bool counts = h.gyro_unit == GyroUnit::counts;
  in.gyro_dph = !counts || o.coefficients.has_value();
  in.compensated = o.coefficients.has_value();
  SeriesBuilder b(in, o, axes_to_read(in.analysed));
  b.reserve(sample_bound(path, format));
  ImuChunk chunk;
  std::size_t index = 0;
  const double dt = in.dt_s;
  while (reader->read(chunk, kImuChunkSamples)) {
    for (std::size_t k = 0; k < chunk.size(); ++k, ++index) {
      const auto c = static_cast<Eigen::Index>(k);
      Eigen::Vector3d w = gyro_model_rate(h, chunk.gyro.col(c), dt);
      if (o.coefficients) w = compensate(*o.coefficients, w);
      const Eigen::Vector3d a =
          h.has_accel ? Eigen::Vector3d(accel_increment_mps(h, chunk.accel.col(c), dt) / dt)
                      : Eigen::Vector3d::Zero();
      b.add(index, chunk.t_s[k], w, a);
    }
    if (progress) progress(reader->fraction_read());
  }
}

}  // namespace

void AllanInputOptions::validate() const {
  if (format == LogFormat::positions_csv) {
    throw_option_error("--format", "a positions CSV holds means; the Allan deviation needs a log");
  }
  csv.validate();
  if (std::isnan(start_s) || std::isnan(end_s) || !(end_s > start_s)) {
    throw_option_error("allan.start_s",
                       fmt::format("the window [{}, {}] s is empty", start_s, end_s));
  }
  require_in_range("allan.max_step_deviation", max_step_deviation, 0.0, 0.5);
  if (std::none_of(axes.begin(), axes.end(), [](bool b) { return b; })) {
    throw_option_error("allan.axes", "no axis selected");
  }
  if (coefficients) coefficients->validate(coefficients_source);
}

std::array<bool, kAllanAxes> parse_allan_axes(std::string_view text) {
  std::array<bool, kAllanAxes> axes{};
  std::size_t p = 0;
  while (p <= text.size()) {
    const std::size_t q = std::min(text.find(',', p), text.size());
    axes[static_cast<std::size_t>(parse_enum(kAllanAxisNames, text.substr(p, q - p), "--axes"))] =
        true;
    p = q + 1;
  }
  return axes;
}

std::string AllanInput::summary() const {
  return fmt::format("{}: {} samples at {:.6g} s ({:.6g} s from t = {:.6g} s), {}; gyro {} -> {}",
                     source, samples, dt_s, duration_s, t_begin_s, format, raw_gyro_unit,
                     gyro_unit());
}

AllanInput read_allan_input(const fs::path& path, const AllanInputOptions& o,
                            const std::function<void(double)>& progress) {
  o.validate();
  AllanInput in;
  in.source = path.string();
  in.coefficients_source = o.coefficients_source;
  const LogFormat format = resolve_format(path, o.format, o.csv.layout_given());
  switch (log_format_info(format).content) {
    case LogContent::positions:
      throw_input_error(in.source, 0,
                        "a positions CSV holds position means; the Allan deviation needs the "
                        "samples (a log)");
    case LogContent::samples:
      read_samples(path, o, in);
      break;
    case LogContent::stream:
      read_imu(path, format, o, in, progress);
      break;
  }
  in.duration_s = static_cast<double>(in.samples) * in.dt_s;
  if (in.samples == 0) {
    throw_input_error(
        in.source, 0,
        fmt::format("no samples in the time window [{:.10g}, {:.10g}] s", o.start_s, o.end_s));
  }
  if (!in.gyro_dph) {
    in.notes.emplace_back(kOutputUnitsNote);
  } else if (in.compensated) {
    in.notes.push_back(fmt::format(
        "gyro outputs compensated to deg/h with {}",
        in.coefficients_source.empty() ? std::string("coefficients") : in.coefficients_source));
  }
  return in;
}

}  // namespace fogcal
