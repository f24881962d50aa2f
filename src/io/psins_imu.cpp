#include "fogcal/io/psins_imu.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <system_error>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/input_file.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/imu_reader.hpp"
#include "io/detail/imu_readers.hpp"
#include "io/detail/line_scanner.hpp"

namespace fogcal {

namespace {

class PsinsTextReader : public ImuReader {
 public:
  explicit PsinsTextReader(const std::filesystem::path& path) : scan_(path) {
    header_.source = scan_.source();
    header_.kind = ImuKind::increment;
    header_.gyro_unit = GyroUnit::rad;
    header_.accel_unit = AccelUnit::mps;
    double head[3][7] = {};
    for (int r = 0; r < 3; ++r) {
      if (!next_row(head[r])) {
        throw_input_error(header_.source, 0,
                          fmt::format("PSINS header incomplete: {} of 3 header rows", r));
      }
    }
    const double dt_ms = head[1][4];
    g_ = head[1][5];
    if (!(dt_ms > 0.0)) {
      throw_input_error(header_.source, 0,
                        fmt::format("sampling interval must be > 0 ms, got {}", dt_ms));
    }
    if (!(g_ > 9.0 && g_ < 10.5)) {
      throw_input_error(header_.source, 0, fmt::format("gravity {} m/s^2 is implausible", g_));
    }
    for (int i = 0; i < 6; ++i) {
      if (!(head[2][i] > 0.0)) {
        throw_input_error(header_.source, 0, "scale factors (3rd header row) must be > 0");
      }
      scale_[i] = head[2][i];
    }
    header_.dt_s = dt_ms * 1e-3;
    // Header row 1 is pitch, roll, yaw (PSINS order).
    header_.att0 = Attitude{head[0][1], head[0][0], head[0][2]};
    header_.vel0_enu = Eigen::Vector3d(head[0][3], head[0][4], head[0][5]);
    header_.pos0 = Geodetic::from_degrees(head[1][0], head[1][1], head[1][2]);
    header_.gravity_mps2 = g_;
    t0_ = head[1][3];
    header_done_ = true;
    steps_ = io::detail::TimeStepCheck(header_.dt_s);
  }

  double fraction_read() const override { return scan_.fraction_read(); }

  bool read(ImuChunk& chunk, std::size_t max_samples) override {
    chunk.reset(max_samples);
    double r[7];
    while (chunk.size() < max_samples && next_row(r)) {
      // Without a time column the rows are taken as uninterrupted (missing rows are invisible).
      const double t =
          timed_ ? r[6] : t0_ + static_cast<double>(samples_ + chunk.size() + 1) * header_.dt_s;
      if (timed_) {
        if (const std::string what = steps_.check(t); !what.empty()) scan_.fail(what);
      }
      Eigen::Vector3d g, a;
      for (int i = 0; i < 3; ++i) {
        g[i] = r[i] * scale_[i] * units::kArcsec;
        a[i] = r[i + 3] * scale_[i + 3] * 1e-6 * g_;
      }
      chunk.push(t, g, a);
    }
    samples_ += chunk.size();
    if (chunk.size() == 0 && samples_ == 0) scan_.fail("no samples after the header");
    return chunk.size() > 0;
  }

 private:
  // The next non-comment row of 6 numbers (7 with a time column after the header: every sample
  // row then has one); false at the end of the file.
  bool next_row(double* v) {
    std::string_view line;
    while (scan_.next(line)) {
      const std::size_t first = line.find_first_not_of(" \t\r");
      if (first == std::string_view::npos || line[first] == '%') continue;
      io::detail::split_whitespace(line, fields_);
      for (std::size_t i = 0; i < fields_.size(); ++i) {
        double x = 0.0;
        if (!io::detail::parse_double(fields_[i], x)) {
          scan_.fail_at(fields_[i], fmt::format("expected numbers, found '{}'", fields_[i]));
        }
        if (i < 7) v[i] = x;
      }
      // Header rows hold 6 numbers; sample rows 6, or 7 with the time (s) last, in every row.
      if (header_done_ && samples_seen_ == 0) timed_ = fields_.size() == 7;
      const std::size_t expected = timed_ ? 7 : 6;
      if (fields_.size() != expected) {
        scan_.fail(fmt::format("expected {} fields, found {}{}", expected, fields_.size(),
                               scan_.unterminated() ? " (truncated last line)" : ""));
      }
      if (header_done_) ++samples_seen_;
      return true;
    }
    return false;
  }

  io::detail::LineScanner scan_;
  std::vector<std::string_view> fields_;
  double scale_[6] = {};
  double g_ = 0.0;
  double t0_ = 0.0;
  bool header_done_ = false;
  bool timed_ = false;  ///< the sample rows carry a 7th column, the time (s)
  std::size_t samples_seen_ = 0;
  io::detail::TimeStepCheck steps_;
};

class PsinsBinaryReader : public ImuReader {
 public:
  PsinsBinaryReader(const std::filesystem::path& path, int value_bytes)
      : bytes_(value_bytes), record_(7 * static_cast<std::size_t>(value_bytes)) {
    static_assert(std::endian::native == std::endian::little,
                  "PSINS binary logs are little-endian");
    header_.source = path.string();
    header_.kind = ImuKind::increment;
    header_.gyro_unit = GyroUnit::rad;
    header_.accel_unit = AccelUnit::mps;
    const auto size = check_input_file(path);
    if (size == 0 || size % record_ != 0) {
      throw_input_error(header_.source, 0,
                        fmt::format("{} bytes is not a whole number of {}-byte records (7 x "
                                    "float{}): truncated, or the other width (--format "
                                    "psins-bin{})",
                                    size, record_, 8 * bytes_, bytes_ == 8 ? 32 : 64));
    }
    records_ = size / record_;
    file_ = std::fopen(path.c_str(), "rb");
    if (file_ == nullptr) throw_input_error(header_.source, 0, "cannot be opened for reading");
    // The interval is the first time step: peek at the first two records.
    if (records_ < 2) throw_input_error(header_.source, 0, "fewer than 2 records");
    double r0[7], r1[7];
    read_record(r0);
    read_record(r1);
    header_.dt_s = r1[6] - r0[6];
    if (!(header_.dt_s > 0.0)) {
      throw_input_error(
          header_.source, 0,
          fmt::format("record 2: time {} does not increase (record 1: {})", r1[6], r0[6]));
    }
    std::rewind(file_);
    steps_ = io::detail::TimeStepCheck(header_.dt_s);
  }
  ~PsinsBinaryReader() override {
    if (file_ != nullptr) std::fclose(file_);
  }

  double fraction_read() const override {
    return static_cast<double>(samples_) / static_cast<double>(records_);
  }

  bool read(ImuChunk& chunk, std::size_t max_samples) override {
    chunk.reset(max_samples);
    double v[7];
    while (chunk.size() < max_samples && samples_ + chunk.size() < records_) {
      read_record(v);
      const std::size_t index = samples_ + chunk.size() + 1;
      for (double x : v) {
        if (!std::isfinite(x)) {
          throw_input_error(header_.source, 0,
                            fmt::format("record {}: a value is not finite", index));
        }
      }
      if (const std::string what = steps_.check(v[6]); !what.empty()) {
        throw_input_error(header_.source, 0, fmt::format("record {}: {}", index, what));
      }
      chunk.push(v[6], Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(v[3], v[4], v[5]));
    }
    samples_ += chunk.size();
    return chunk.size() > 0;
  }

 private:
  void read_record(double* v) {
    unsigned char raw[56];
    if (std::fread(raw, 1, record_, file_) != record_) {
      throw_input_error(header_.source, 0, "read error");
    }
    for (int i = 0; i < 7; ++i) {
      if (bytes_ == 8) {
        std::memcpy(&v[i], raw + 8 * i, 8);
      } else {
        float f = 0.0f;
        std::memcpy(&f, raw + 4 * i, 4);
        v[i] = f;
      }
    }
  }

  int bytes_;
  std::size_t record_;
  std::size_t records_ = 0;
  std::FILE* file_ = nullptr;
  io::detail::TimeStepCheck steps_;
};

}  // namespace

namespace io::detail {
std::unique_ptr<ImuReader> make_psins_text_reader(const std::filesystem::path& path) {
  return std::make_unique<PsinsTextReader>(path);
}
std::unique_ptr<ImuReader> make_psins_binary_reader(const std::filesystem::path& path,
                                                    int value_bytes) {
  return std::make_unique<PsinsBinaryReader>(path, value_bytes);
}
}  // namespace io::detail

ImuLog si_increments(const RawImuLog& log) {
  log.validate();
  if (log.gyro_unit == GyroUnit::counts) {
    throw_option_error("coefficients", fmt::format("'{}' holds raw gyro counts: a coefficient set "
                                                   "is needed to compensate them",
                                                   log.source));
  }
  ImuLog out = imu_log_like(log);
  out.t_s = log.t_s;
  const auto n = static_cast<Eigen::Index>(log.size());
  if (log.gyro_unit == GyroUnit::rad && log.accel_unit == AccelUnit::mps) {
    out.dtheta_rad = log.gyro;  // already SI increments: exact
    if (log.has_accel) out.dv_mps = log.accel;
    return out;
  }
  out.dtheta_rad.resize(3, n);
  if (log.has_accel) out.dv_mps.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double T = k > 0 ? log.t_s[k] - log.t_s[k - 1] : log.dt_s;
    out.dtheta_rad.col(k) = gyro_model_rate(log, log.gyro.col(k), T) * (units::kDph * T);
    if (log.has_accel) out.dv_mps.col(k) = accel_increment_mps(log, log.accel.col(k), T);
  }
  return out;
}

ImuLog read_psins_imu(const std::filesystem::path& path) {
  return si_increments(read_imu_log(path, ImuFormat::psins));
}

void write_psins_imu(const std::filesystem::path& path, const ImuLog& log, bool force) {
  const double g = log.gravity_mps2.value_or(9.780327);
  const double gs = 0.1, as = 125.0;
  const Attitude att = log.att0.value_or(Attitude{});
  const Eigen::Vector3d vel = log.vel0_enu.value_or(Eigen::Vector3d::Zero());
  const Geodetic pos = log.pos0.value_or(Geodetic{});
  AtomicOutputFile out(path, force);
  fmt::memory_buffer buf;
  auto it = std::back_inserter(buf);
  fmt::format_to(it, "% PSINS-format IMU log written by fogcal\n");
  fmt::format_to(it, "{:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f}\n", att.pitch_deg, att.roll_deg,
                 att.yaw_deg, vel[0], vel[1], vel[2]);
  const double t0 = log.t_s.empty() ? 0.0 : log.t_s.front() - log.dt_s;
  fmt::format_to(it, "{:.8f} {:.8f} {:.3f} {:.8f} {:.8f} {:.6f}\n", pos.lat_deg(), pos.lon_deg(),
                 pos.h_m, t0, log.dt_s * 1e3, g);
  fmt::format_to(it, "{} {} {} {} {} {}\n", gs, gs, gs, as, as, as);
  // Rounding carries the remainder to the next sample so that integrated angles stay exact.
  Eigen::Vector3d carry_g = Eigen::Vector3d::Zero(), carry_a = Eigen::Vector3d::Zero();
  for (Eigen::Index k = 0; k < log.dtheta_rad.cols(); ++k) {
    long c[6];
    for (int i = 0; i < 3; ++i) {
      const double cg = log.dtheta_rad(i, k) / (gs * units::kArcsec) + carry_g[i];
      c[i] = std::lround(cg);
      carry_g[i] = cg - static_cast<double>(c[i]);
      const double dv = log.has_accel() ? log.dv_mps(i, k) : 0.0;
      const double ca = dv / (as * 1e-6 * g) + carry_a[i];
      c[i + 3] = std::lround(ca);
      carry_a[i] = ca - static_cast<double>(c[i + 3]);
    }
    fmt::format_to(it, "{} {} {} {} {} {}\n", c[0], c[1], c[2], c[3], c[4], c[5]);
    if (buf.size() > (1u << 16)) {
      out.write(std::string_view(buf.data(), buf.size()));
      buf.clear();
    }
  }
  out.write(std::string_view(buf.data(), buf.size()));
  out.commit();
}

void write_psins_binary(const std::filesystem::path& path, const ImuLog& log, int value_bytes,
                        bool force) {
  if (value_bytes != 4 && value_bytes != 8) throw_option_error("value_bytes", "must be 4 or 8");
  AtomicOutputFile out(path, force);
  std::string rec;
  for (std::size_t k = 0; k < log.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    const double v[7] = {log.dtheta_rad(0, c),
                         log.dtheta_rad(1, c),
                         log.dtheta_rad(2, c),
                         log.has_accel() ? log.dv_mps(0, c) : 0.0,
                         log.has_accel() ? log.dv_mps(1, c) : 0.0,
                         log.has_accel() ? log.dv_mps(2, c) : 0.0,
                         log.t_s[k]};
    rec.clear();
    for (double x : v) {
      if (value_bytes == 8) {
        rec.append(reinterpret_cast<const char*>(&x), 8);
      } else {
        const float f = static_cast<float>(x);
        rec.append(reinterpret_cast<const char*>(&f), 4);
      }
    }
    out.write(rec);
  }
  out.commit();
}

}  // namespace fogcal
