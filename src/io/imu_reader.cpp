#include "fogcal/io/imu_reader.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <utility>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/input_file.hpp"
#include "fogcal/geo/attitude.hpp"
#include "fogcal/io/axes_map.hpp"
#include "fogcal/io/delimited_csv.hpp"
#include "io/detail/imu_readers.hpp"

namespace fogcal {

void ImuChunk::reset(std::size_t n) {
  t_s.clear();
  t_s.reserve(n);
  if (static_cast<std::size_t>(gyro.cols()) < n) {
    gyro.resize(3, static_cast<Eigen::Index>(n));
    accel.resize(3, static_cast<Eigen::Index>(n));
  }
}

void ImuChunk::push(double t, const Eigen::Vector3d& g, const Eigen::Vector3d& a) {
  const auto k = static_cast<Eigen::Index>(t_s.size());
  if (k >= gyro.cols()) {
    gyro.conservativeResize(3, 2 * k + 16);
    accel.conservativeResize(3, 2 * k + 16);
  }
  gyro.col(k) = g;
  accel.col(k) = a;
  t_s.push_back(t);
}

namespace io::detail {

std::string TimeStepCheck::check(double t) {
  std::string what;
  if (count_ > 0) {
    const double step = t - prev_;
    if (!(step > 0.0)) {
      what = fmt::format("time {} does not increase (previous {})", t, prev_);
    } else if (dt_s_ <= 0.0) {
      dt_s_ = step;  // learnt from the first step
    } else if (step < 0.5 * dt_s_) {
      what = fmt::format(
          "time step {:.6g} s from {} is shorter than the sample interval {} s (a rate change or "
          "a wrong dt_s)",
          step, prev_, dt_s_);
    } else if (step > 1.5 * dt_s_) {
      ++gaps_;  // missing rows: the consumers judge them (calibrate reports, navigate refuses)
    }
  }
  prev_ = t;
  ++count_;
  return what;
}

namespace {

class MemoryReader : public ImuReader {
 public:
  explicit MemoryReader(const RawImuLog& log) : log_(log) {
    log.validate();
    header_ = log;
  }
  double fraction_read() const override {
    return log_.size() > 0 ? static_cast<double>(samples_) / static_cast<double>(log_.size()) : 1.0;
  }
  bool read(ImuChunk& chunk, std::size_t max_samples) override {
    chunk.reset(max_samples);
    const std::size_t end = std::min(log_.size(), samples_ + max_samples);
    for (std::size_t k = samples_; k < end; ++k) {
      const auto c = static_cast<Eigen::Index>(k);
      chunk.push(log_.t_s[k], log_.gyro.col(c), log_.accel.col(c));
    }
    samples_ = end;
    return chunk.size() > 0;
  }

 private:
  const RawImuLog& log_;
};

// Another reader's samples with the file's body axes mapped onto fogcal's.
class AxesMappedReader : public ImuReader {
 public:
  AxesMappedReader(std::unique_ptr<ImuReader> inner, const AxesMap& map)
      : inner_(std::move(inner)), map_(map) {
    header_ = inner_->header();
    if (header_.att0) {
      Eigen::Matrix3d m;
      for (int i = 0; i < 3; ++i) m.col(i) = map_.apply(Eigen::Vector3d::Unit(i));
      header_.att0 = attitude_from_dcm(dcm_from_attitude(*header_.att0) * m.transpose());
    }
  }
  double fraction_read() const override { return inner_->fraction_read(); }
  bool read(ImuChunk& chunk, std::size_t max_samples) override {
    const bool more = inner_->read(chunk, max_samples);
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(chunk.size()); ++k) {
      chunk.gyro.col(k) = map_.apply(chunk.gyro.col(k));
      chunk.accel.col(k) = map_.apply(chunk.accel.col(k));
    }
    samples_ = inner_->samples_read();
    return more;
  }

 private:
  std::unique_ptr<ImuReader> inner_;
  AxesMap map_;
};

}  // namespace
}  // namespace io::detail

ImuFormat detect_imu_format(const std::filesystem::path& path) {
  const LogFormat f = detect_format(path);
  if (log_format_info(f).content != LogContent::stream) {
    throw_input_error(path.string(), 0,
                      fmt::format("read as {} ({}): not an IMU log (a fogcal IMU CSV, a "
                                  "delimited CSV, a PSINS log or FRD increments){}",
                                  to_string(f), log_format_info(f).summary,
                                  f == LogFormat::samples_csv
                                      ? "; its samples can be read as a delimited CSV: give "
                                        "--format csv"
                                      : ""));
  }
  return f;
}

std::unique_ptr<ImuReader> open_imu_reader(const std::filesystem::path& path, ImuFormat format) {
  return open_imu_reader(path, format, DelimitedCsvOptions{});
}

std::unique_ptr<ImuReader> open_imu_reader(const std::filesystem::path& path, ImuFormat format,
                                           const DelimitedCsvOptions& csv) {
  if (format == ImuFormat::automatic) {
    format = csv.layout_given() ? resolve_format(path, format, true) : detect_imu_format(path);
  }
  switch (format) {
    case ImuFormat::imu_csv:
      return io::detail::make_imu_csv_reader(path);
    case ImuFormat::csv:
      return open_delimited_csv(path, csv);
    case ImuFormat::psins:
      return io::detail::make_psins_text_reader(path);
    case ImuFormat::psins_bin32:
      return io::detail::make_psins_binary_reader(path, 4);
    case ImuFormat::psins_bin64:
      return io::detail::make_psins_binary_reader(path, 8);
    case ImuFormat::increments:
      return io::detail::make_increments_reader(path);
    case ImuFormat::positions_csv:
    case ImuFormat::samples_csv:
    case ImuFormat::automatic:
      break;
  }
  throw_option_error("format", fmt::format("'{}' is not an IMU log format (a stream of samples: "
                                           "imu-csv, csv, psins, psins-bin32, psins-bin64, "
                                           "increments)",
                                           to_string(format)));
}

std::unique_ptr<ImuReader> map_axes(std::unique_ptr<ImuReader> reader, const AxesMap& map) {
  if (map.identity()) return reader;
  return std::make_unique<io::detail::AxesMappedReader>(std::move(reader), map);
}

std::unique_ptr<ImuReader> memory_imu_reader(const RawImuLog& log) {
  return std::make_unique<io::detail::MemoryReader>(log);
}

RawImuLog read_all(ImuReader& reader, std::size_t expected_samples) {
  RawImuLog log;
  static_cast<ImuHeader&>(log) = reader.header();
  ImuChunk chunk;
  // Straight into the log's matrices (grown by realloc when the hint was short, trimmed at the
  // end): one copy per sample, from the chunk.
  auto capacity = static_cast<Eigen::Index>(expected_samples);
  log.t_s.reserve(expected_samples);
  log.gyro.resize(3, capacity);
  log.accel.resize(3, capacity);
  Eigen::Index n = 0;
  while (reader.read(chunk, kImuChunkSamples)) {
    const auto m = static_cast<Eigen::Index>(chunk.size());
    if (n + m > capacity) {
      capacity = std::max(2 * capacity, n + m);
      log.gyro.conservativeResize(3, capacity);
      log.accel.conservativeResize(3, capacity);
    }
    log.t_s.insert(log.t_s.end(), chunk.t_s.begin(), chunk.t_s.end());
    log.gyro.middleCols(n, m) = chunk.gyro.leftCols(m);
    log.accel.middleCols(n, m) = chunk.accel.leftCols(m);
    n += m;
  }
  if (log.t_s.empty()) throw_input_error(log.source, 0, "no samples");
  log.gyro.conservativeResize(3, n);
  log.accel.conservativeResize(3, n);
  return log;
}

RawImuLog read_imu_log(const std::filesystem::path& path, ImuFormat format) {
  return read_imu_log(path, format, DelimitedCsvOptions{});
}

RawImuLog read_imu_log(const std::filesystem::path& path, ImuFormat format,
                       const DelimitedCsvOptions& csv) {
  const std::unique_ptr<ImuReader> reader = open_imu_reader(path, format, csv);
  return read_all(*reader);
}

}  // namespace fogcal
