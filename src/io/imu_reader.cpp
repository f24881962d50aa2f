#include "fogcal/io/imu_reader.hpp"

#include <cstdio>
#include <fstream>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/input_file.hpp"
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

}  // namespace
}  // namespace io::detail

ImuFormat detect_imu_format(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".imu") return ImuFormat::psins;
  if (ext == ".bin" || ext == ".bin64") return ImuFormat::psins_bin64;
  if (ext == ".bin32") return ImuFormat::psins_bin32;
  check_input_file(path);
  const std::string first = read_first_line(path);
  if (first.rfind("# fogcal-imu", 0) == 0) return ImuFormat::imu_csv;
  return ImuFormat::increments;  // PSINS text is recognised by its .imu extension
}

std::unique_ptr<ImuReader> open_imu_reader(const std::filesystem::path& path, ImuFormat format) {
  if (format == ImuFormat::automatic) format = detect_imu_format(path);
  switch (format) {
    case ImuFormat::imu_csv:
      return io::detail::make_imu_csv_reader(path);
    case ImuFormat::psins:
      return io::detail::make_psins_text_reader(path);
    case ImuFormat::psins_bin32:
      return io::detail::make_psins_binary_reader(path, 4);
    case ImuFormat::psins_bin64:
      return io::detail::make_psins_binary_reader(path, 8);
    case ImuFormat::increments:
      return io::detail::make_increments_reader(path);
    case ImuFormat::automatic:
      break;
  }
  throw_option_error("format", "no reader for this format");
}

std::unique_ptr<ImuReader> memory_imu_reader(const RawImuLog& log) {
  return std::make_unique<io::detail::MemoryReader>(log);
}

RawImuLog read_all(ImuReader& reader) {
  RawImuLog log;
  static_cast<ImuHeader&>(log) = reader.header();
  ImuChunk chunk;
  std::vector<double> g, a;
  while (reader.read(chunk, kImuChunkSamples)) {
    for (std::size_t k = 0; k < chunk.size(); ++k) {
      const auto c = static_cast<Eigen::Index>(k);
      log.t_s.push_back(chunk.t_s[k]);
      g.insert(g.end(), {chunk.gyro(0, c), chunk.gyro(1, c), chunk.gyro(2, c)});
      a.insert(a.end(), {chunk.accel(0, c), chunk.accel(1, c), chunk.accel(2, c)});
    }
  }
  if (log.t_s.empty()) throw_input_error(log.source, 0, "no samples");
  const auto n = static_cast<Eigen::Index>(log.t_s.size());
  log.gyro = Eigen::Map<const Eigen::Matrix3Xd>(g.data(), 3, n);
  log.accel = Eigen::Map<const Eigen::Matrix3Xd>(a.data(), 3, n);
  return log;
}

RawImuLog read_imu_log(const std::filesystem::path& path, ImuFormat format) {
  const std::unique_ptr<ImuReader> reader = open_imu_reader(path, format);
  return read_all(*reader);
}

}  // namespace fogcal
