#include "fogcal/io/increments_text.hpp"

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/psins_imu.hpp"
#include "io/detail/imu_readers.hpp"
#include "io/detail/line_scanner.hpp"

namespace fogcal {

namespace {

constexpr std::string_view kFieldNames[7] = {
    "field 1 (t)",    "field 2 (dtheta_x)", "field 3 (dtheta_y)", "field 4 (dtheta_z)",
    "field 5 (dv_x)", "field 6 (dv_y)",     "field 7 (dv_z)"};

class IncrementsReader : public ImuReader {
 public:
  explicit IncrementsReader(const std::filesystem::path& path) : scan_(path) {
    header_.source = scan_.source();
    header_.kind = ImuKind::increment;
    header_.gyro_unit = GyroUnit::rad;
    header_.accel_unit = AccelUnit::mps;
    // The interval is the first time step: read the first two samples ahead.
    for (int i = 0; i < 2; ++i) {
      if (!next_sample(ahead_[i])) {
        throw_input_error(header_.source, scan_.line_number(), "fewer than 2 samples");
      }
    }
    header_.dt_s = steps_.dt_s();
  }

  double fraction_read() const override { return scan_.fraction_read(); }

  bool read(ImuChunk& chunk, std::size_t max_samples) override {
    chunk.reset(max_samples);
    double v[7];
    while (chunk.size() < max_samples) {
      if (pending_ < 2) {
        std::copy(ahead_[pending_], ahead_[pending_] + 7, v);
        ++pending_;
      } else if (!next_sample(v)) {
        break;
      }
      // FRD -> RFU.
      chunk.push(v[0], Eigen::Vector3d(v[2], v[1], -v[3]), Eigen::Vector3d(v[5], v[4], -v[6]));
    }
    samples_ += chunk.size();
    return chunk.size() > 0;
  }

 private:
  bool next_sample(double* v) {
    std::string_view line;
    while (scan_.next(line)) {
      const std::size_t first = line.find_first_not_of(" \t\r");
      if (first == std::string_view::npos || line[first] == '#' || line[first] == '%') continue;
      io::detail::split_whitespace(line, fields_);
      if (fields_.size() > 7) scan_.fail("more than 7 fields (t dtheta[3] dv[3])");
      for (std::size_t i = 0; i < fields_.size(); ++i) {
        v[i] = scan_.number(fields_[i], kFieldNames[i]);
      }
      if (fields_.size() != 7) {
        scan_.fail(fmt::format("expected 7 fields (t dtheta[3] dv[3]), found {}{}", fields_.size(),
                               scan_.unterminated() ? " (truncated last line)" : ""));
      }
      if (const std::string what = steps_.check(v[0]); !what.empty()) scan_.fail(what);
      return true;
    }
    return false;
  }

  io::detail::LineScanner scan_;
  io::detail::TimeStepCheck steps_;
  std::vector<std::string_view> fields_;
  double ahead_[2][7] = {};
  int pending_ = 0;
};

}  // namespace

namespace io::detail {
std::unique_ptr<ImuReader> make_increments_reader(const std::filesystem::path& path) {
  return std::make_unique<IncrementsReader>(path);
}
}  // namespace io::detail

ImuLog read_increments_text(const std::filesystem::path& path) {
  return si_increments(read_imu_log(path, ImuFormat::increments));
}

void write_increments_text(const std::filesystem::path& path, const ImuLog& log, bool force) {
  AtomicOutputFile out(path, force);
  fmt::memory_buffer buf;
  auto it = std::back_inserter(buf);
  fmt::format_to(it, "# t_s dtheta_x dtheta_y dtheta_z (rad) dv_x dv_y dv_z (m/s), body FRD\n");
  for (std::size_t k = 0; k < log.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    const auto& a = log.dtheta_rad;
    fmt::format_to(it, "{:.17g} {:.17g} {:.17g} {:.17g}", log.t_s[k], a(1, c), a(0, c), -a(2, c));
    if (log.has_accel()) {
      const auto& v = log.dv_mps;
      fmt::format_to(it, " {:.17g} {:.17g} {:.17g}\n", v(1, c), v(0, c), -v(2, c));
    } else {
      fmt::format_to(it, " 0 0 0\n");
    }
    if (buf.size() > (1u << 16)) {
      out.write(std::string_view(buf.data(), buf.size()));
      buf.clear();
    }
  }
  out.write(std::string_view(buf.data(), buf.size()));
  out.commit();
}

}  // namespace fogcal
