#include "fogcal/io/imu_csv.hpp"

#include <fstream>
#include <map>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/input_file.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/io/imu_reader.hpp"
#include "io/detail/imu_readers.hpp"
#include "io/detail/line_scanner.hpp"

namespace fogcal {

namespace {

constexpr std::string_view kMagic = "# fogcal-imu";
constexpr std::string_view kColumns = "t_s,gx,gy,gz,ax,ay,az";
constexpr std::string_view kColumnNames[7] = {"column 't_s'", "column 'gx'", "column 'gy'",
                                              "column 'gz'",  "column 'ax'", "column 'ay'",
                                              "column 'az'"};

// fogcal 0.1 wrote these unit names; they are still read.
constexpr std::pair<std::string_view, std::string_view> kLegacyUnits[] = {
    {"output", "counts"}, {"dph", "deg/h"}, {"rad_s", "rad/s"}, {"mps2", "m/s^2"}, {"mps", "m/s"}};

std::string_view canonical_unit(std::string_view u) {
  for (const auto& [old_name, name] : kLegacyUnits) {
    if (u == old_name) return name;
  }
  return u;
}

class ImuCsvReader : public ImuReader {
 public:
  explicit ImuCsvReader(const std::filesystem::path& path) : scan_(path) {
    header_.source = scan_.source();
    read_magic_line();
    read_column_header();
  }

  double fraction_read() const override { return scan_.fraction_read(); }

  bool read(ImuChunk& chunk, std::size_t max_samples) override {
    chunk.reset(max_samples);
    std::string_view line;
    while (chunk.size() < max_samples && scan_.next(line)) {
      const std::string_view t = io::detail::trim(line);
      if (t.empty() || t.front() == '#') continue;
      io::detail::split(t, ',', fields_);
      if (fields_.size() != 7) {
        scan_.fail(fmt::format("expected 7 fields (t_s,gx,gy,gz,ax,ay,az), found {}{}",
                               fields_.size(),
                               scan_.unterminated() ? " (truncated last line)" : ""));
      }
      double v[7];
      for (std::size_t i = 0; i < 7; ++i) v[i] = scan_.number(fields_[i], kColumnNames[i]);
      if (const std::string what = steps_.check(v[0]); !what.empty()) scan_.fail(what);
      chunk.push(v[0], Eigen::Vector3d(v[1], v[2], v[3]), Eigen::Vector3d(v[4], v[5], v[6]));
    }
    samples_ += chunk.size();
    if (chunk.size() == 0 && samples_ == 0) scan_.fail("no samples after the header");
    return chunk.size() > 0;
  }

 private:
  void read_magic_line() {
    std::string_view line;
    if (!scan_.next(line) || io::detail::trim(line).rfind(kMagic, 0) != 0) {
      throw_input_error(header_.source, 1,
                        "expected the first line '# fogcal-imu version=1 kind=... gyro_unit=... "
                        "accel_unit=... dt_s=...'");
    }
    std::map<std::string, std::string, std::less<>> kv;
    std::vector<std::string_view> tokens;
    io::detail::split_whitespace(io::detail::trim(line).substr(kMagic.size()), tokens);
    for (const std::string_view tok : tokens) {
      const std::size_t eq = tok.find('=');
      if (eq == std::string_view::npos) {
        scan_.fail_at(tok, fmt::format("expected key=value, found '{}'", tok));
      }
      kv.emplace(std::string(tok.substr(0, eq)), std::string(tok.substr(eq + 1)));
    }
    auto take = [&](std::string_view key) -> std::optional<std::string> {
      const auto it = kv.find(key);
      if (it == kv.end()) return std::nullopt;
      std::string v = it->second;
      kv.erase(it);
      return v;
    };
    auto number = [&](std::string_view key) -> std::optional<double> {
      const auto v = take(key);
      if (!v) return std::nullopt;
      double d = 0.0;
      if (!io::detail::parse_double(*v, d)) {
        scan_.fail(fmt::format("{}={} is not a finite number", key, *v));
      }
      return d;
    };
    if (const auto ver = take("version"); ver && *ver != "1") {
      scan_.fail(fmt::format("version={} not supported (expected 1)", *ver));
    }
    ImuHeader& h = header_;
    const auto kind = take("kind");
    if (!kind) scan_.fail("kind= is missing (rate | increment)");
    h.kind = parse_unit(kImuKindNames, *kind, "kind");
    const auto gu = take("gyro_unit");
    if (!gu) scan_.fail("gyro_unit= is missing (" + enum_choices(kGyroUnitNames) + ")");
    h.gyro_unit = parse_unit(kGyroUnitNames, *gu, "gyro_unit");
    const auto au = take("accel_unit");
    if (!au) scan_.fail("accel_unit= is missing (" + enum_choices(kAccelUnitNames) + ")");
    h.accel_unit = parse_unit(kAccelUnitNames, *au, "accel_unit");
    const auto dt = number("dt_s");
    if (!dt) scan_.fail("dt_s= is missing");
    h.dt_s = *dt;
    const auto lat = number("lat_deg");
    const auto lon = number("lon_deg");
    const auto hm = number("h_m");
    if (lat || lon) {
      if (!lat || !lon) scan_.fail("lat_deg and lon_deg go together");
      h.pos0 = Geodetic::from_degrees(*lat, *lon, hm.value_or(0.0));
    }
    const auto roll = number("roll_deg");
    const auto pitch = number("pitch_deg");
    const auto yaw = number("yaw_deg");
    if (roll || pitch || yaw) {
      if (!roll || !pitch || !yaw) scan_.fail("roll_deg, pitch_deg and yaw_deg go together");
      h.att0 = Attitude{*roll, *pitch, *yaw};
    }
    const auto ve = number("ve_mps");
    const auto vn = number("vn_mps");
    const auto vu = number("vu_mps");
    if (ve || vn || vu)
      h.vel0_enu = Eigen::Vector3d(ve.value_or(0), vn.value_or(0), vu.value_or(0));
    if (!kv.empty())
      scan_.fail(fmt::format("unknown key '{}' in the fogcal-imu line", kv.begin()->first));
    h.validate();
    steps_ = io::detail::TimeStepCheck(h.dt_s);
  }

  template <typename E, std::size_t N>
  E parse_unit(const EnumTable<E, N>& table, std::string_view text, std::string_view key) {
    try {
      return parse_enum(table, canonical_unit(text), key);
    } catch (const OptionError& e) {
      scan_.fail(e.what());
    }
  }

  void read_column_header() {
    std::string_view line;
    while (scan_.next(line)) {
      const std::string_view t = io::detail::trim(line);
      if (t.empty() || t.front() == '#') continue;
      if (t != kColumns) {
        scan_.fail(fmt::format("expected the header '{}', found '{}'", kColumns, t));
      }
      return;
    }
    scan_.fail("no column header and no samples");
  }

  io::detail::LineScanner scan_;
  io::detail::TimeStepCheck steps_;
  std::vector<std::string_view> fields_;
};

}  // namespace

namespace io::detail {
std::unique_ptr<ImuReader> make_imu_csv_reader(const std::filesystem::path& path) {
  return std::make_unique<ImuCsvReader>(path);
}
}  // namespace io::detail

RawImuLog read_imu_csv(const std::filesystem::path& path) {
  return read_imu_log(path, ImuFormat::imu_csv);
}

bool is_imu_csv(const std::filesystem::path& path) {
  return read_first_line(path).rfind(kMagic, 0) == 0;
}

void write_imu_csv(const std::filesystem::path& path, const RawImuLog& log, bool force,
                   const std::function<void(double)>& progress) {
  log.validate();
  AtomicOutputFile out(path, force);
  fmt::memory_buffer buf;
  auto it = std::back_inserter(buf);
  fmt::format_to(it, "{} version=1 kind={} gyro_unit={} accel_unit={} dt_s={}", kMagic,
                 to_string(log.kind), to_string(log.gyro_unit), to_string(log.accel_unit),
                 log.dt_s);
  if (log.pos0) {
    fmt::format_to(it, " lat_deg={:.12g} lon_deg={:.12g} h_m={:.6g}", log.pos0->lat_deg(),
                   log.pos0->lon_deg(), log.pos0->h_m);
  }
  if (log.att0) {
    fmt::format_to(it, " roll_deg={:.12g} pitch_deg={:.12g} yaw_deg={:.12g}", log.att0->roll_deg,
                   log.att0->pitch_deg, log.att0->yaw_deg);
  }
  if (log.vel0_enu) {
    fmt::format_to(it, " ve_mps={:.12g} vn_mps={:.12g} vu_mps={:.12g}", log.vel0_enu->x(),
                   log.vel0_enu->y(), log.vel0_enu->z());
  }
  fmt::format_to(it, "\n# body frame Right-Forward-Up; t_s = end of each sample interval\n{}\n",
                 kColumns);
  for (std::size_t k = 0; k < log.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    fmt::format_to(it, "{:.10g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}\n", log.t_s[k],
                   log.gyro(0, c), log.gyro(1, c), log.gyro(2, c), log.accel(0, c), log.accel(1, c),
                   log.accel(2, c));
    if (buf.size() > (1u << 16)) {
      out.write(std::string_view(buf.data(), buf.size()));
      buf.clear();
      if (progress) progress(static_cast<double>(k) / static_cast<double>(log.size()));
    }
  }
  out.write(std::string_view(buf.data(), buf.size()));
  out.commit();
}

RawImuLog raw_from_imu_log(const ImuLog& log) {
  RawImuLog r;
  r.kind = ImuKind::increment;
  r.gyro_unit = GyroUnit::rad;
  r.accel_unit = AccelUnit::mps;
  r.dt_s = log.dt_s;
  r.t_s = log.t_s;
  r.gyro = log.dtheta_rad;
  r.has_accel = log.has_accel();
  r.accel = log.has_accel() ? log.dv_mps : Eigen::Matrix3Xd::Zero(3, log.dtheta_rad.cols());
  r.source = log.source;
  r.pos0 = log.pos0;
  r.att0 = log.att0;
  r.vel0_enu = log.vel0_enu;
  r.gravity_mps2 = log.gravity_mps2;
  return r;
}

}  // namespace fogcal
