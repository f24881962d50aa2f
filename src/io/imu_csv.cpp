#include "fogcal/io/imu_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal {

namespace {

constexpr std::string_view kMagic = "# fogcal-imu";

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

bool parse_field(std::string_view tok, double& v) {
  tok = trim(tok);
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty()) return false;
  auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  return ec == std::errc() && p == tok.data() + tok.size() && std::isfinite(v);
}

bool kind_unit_ok(ImuKind k, GyroUnit g, AccelUnit a) {
  if (k == ImuKind::rate) return g != GyroUnit::rad && a == AccelUnit::mps2;
  return (g == GyroUnit::output || g == GyroUnit::rad) && a == AccelUnit::mps;
}

}  // namespace

std::string_view to_string(ImuKind k) {
  return k == ImuKind::rate ? "rate" : "increment";
}
std::string_view to_string(GyroUnit u) {
  switch (u) {
    case GyroUnit::output:
      return "output";
    case GyroUnit::dph:
      return "dph";
    case GyroUnit::rad_s:
      return "rad_s";
    case GyroUnit::rad:
      return "rad";
  }
  return "?";
}
std::string_view to_string(AccelUnit u) {
  return u == AccelUnit::mps2 ? "mps2" : "mps";
}

void RawImuLog::validate() const {
  if (!kind_unit_ok(kind, gyro_unit, accel_unit)) {
    throw_input_error(source, 0,
                      fmt::format("kind={} does not go with gyro_unit={} accel_unit={} (rate: "
                                  "output|dph|rad_s and mps2; increment: output|rad and mps)",
                                  to_string(kind), to_string(gyro_unit), to_string(accel_unit)));
  }
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw_input_error(source, 0, fmt::format("dt_s must be > 0, found {}", dt_s));
  }
  const auto n = static_cast<Eigen::Index>(t_s.size());
  if (gyro.cols() != n || accel.cols() != n) {
    throw_input_error(source, 0,
                      fmt::format("{} time stamps but {} gyro and {} accelerometer samples",
                                  t_s.size(), gyro.cols(), accel.cols()));
  }
}

bool is_imu_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string first;
  std::getline(in, first);
  return first.rfind(kMagic, 0) == 0;
}

RawImuLog read_imu_csv(const std::filesystem::path& path) {
  const std::string text = read_text_file(path);
  const std::string src = path.string();
  RawImuLog log;
  log.source = src;
  std::size_t pos = 0;
  long line_no = 0;
  auto next_line = [&](std::string_view& line, bool& unterminated) {
    if (pos >= text.size()) return false;
    std::size_t nl = text.find('\n', pos);
    unterminated = nl == std::string::npos;
    if (unterminated) nl = text.size();
    line = std::string_view(text.data() + pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    return true;
  };
  std::string_view line;
  bool unterminated = false;
  if (!next_line(line, unterminated) || trim(line).rfind(kMagic, 0) != 0) {
    throw_input_error(src, 1,
                      "expected the first line '# fogcal-imu version=1 kind=... gyro_unit=... "
                      "accel_unit=... dt_s=...'");
  }
  // key=value pairs of the magic line.
  std::map<std::string, std::string, std::less<>> kv;
  {
    std::string_view rest = trim(line).substr(kMagic.size());
    std::size_t i = 0;
    while (i < rest.size()) {
      while (i < rest.size() && (rest[i] == ' ' || rest[i] == '\t')) ++i;
      std::size_t j = i;
      while (j < rest.size() && rest[j] != ' ' && rest[j] != '\t') ++j;
      if (j > i) {
        std::string_view tok = trim(rest.substr(i, j - i));
        const std::size_t eq = tok.find('=');
        if (eq == std::string_view::npos) {
          throw_input_error(src, 1, fmt::format("expected key=value, found '{}'", tok));
        }
        kv.emplace(std::string(tok.substr(0, eq)), std::string(tok.substr(eq + 1)));
      }
      i = j;
    }
  }
  auto take = [&](std::string_view key) -> std::optional<std::string> {
    auto it = kv.find(key);
    if (it == kv.end()) return std::nullopt;
    std::string v = it->second;
    kv.erase(it);
    return v;
  };
  auto number = [&](std::string_view key) -> std::optional<double> {
    auto v = take(key);
    if (!v) return std::nullopt;
    double d = 0.0;
    if (!parse_field(*v, d)) {
      throw_input_error(src, 1, fmt::format("{}={} is not a finite number", key, *v));
    }
    return d;
  };
  if (auto ver = take("version"); ver && *ver != "1") {
    throw_input_error(src, 1, fmt::format("version={} not supported (expected 1)", *ver));
  }
  const auto kind = take("kind");
  if (!kind || (*kind != "rate" && *kind != "increment")) {
    throw_input_error(src, 1, "kind= must be 'rate' or 'increment'");
  }
  log.kind = *kind == "rate" ? ImuKind::rate : ImuKind::increment;
  const auto gu = take("gyro_unit");
  if (!gu) throw_input_error(src, 1, "gyro_unit= is missing (output|dph|rad_s|rad)");
  if (*gu == "output")
    log.gyro_unit = GyroUnit::output;
  else if (*gu == "dph")
    log.gyro_unit = GyroUnit::dph;
  else if (*gu == "rad_s")
    log.gyro_unit = GyroUnit::rad_s;
  else if (*gu == "rad")
    log.gyro_unit = GyroUnit::rad;
  else
    throw_input_error(src, 1, fmt::format("gyro_unit={} unknown (output|dph|rad_s|rad)", *gu));
  const auto au = take("accel_unit");
  if (!au || (*au != "mps2" && *au != "mps")) {
    throw_input_error(src, 1, "accel_unit= must be 'mps2' or 'mps'");
  }
  log.accel_unit = *au == "mps2" ? AccelUnit::mps2 : AccelUnit::mps;
  const auto dt = number("dt_s");
  if (!dt) throw_input_error(src, 1, "dt_s= is missing");
  log.dt_s = *dt;
  const auto lat = number("lat_deg");
  const auto lon = number("lon_deg");
  const auto h = number("h_m");
  if (lat || lon) {
    if (!lat || !lon) throw_input_error(src, 1, "lat_deg and lon_deg go together");
    log.pos0 = Geodetic::from_degrees(*lat, *lon, h.value_or(0.0));
  }
  const auto roll = number("roll_deg");
  const auto pitch = number("pitch_deg");
  const auto yaw = number("yaw_deg");
  if (roll || pitch || yaw) {
    if (!roll || !pitch || !yaw) {
      throw_input_error(src, 1, "roll_deg, pitch_deg and yaw_deg go together");
    }
    log.att0 = Attitude{*roll, *pitch, *yaw};
  }
  const auto ve = number("ve_mps");
  const auto vn = number("vn_mps");
  const auto vu = number("vu_mps");
  if (ve || vn || vu)
    log.vel0_enu = Eigen::Vector3d(ve.value_or(0), vn.value_or(0), vu.value_or(0));
  if (!kv.empty()) {
    throw_input_error(src, 1,
                      fmt::format("unknown key '{}' in the fogcal-imu line", kv.begin()->first));
  }
  log.validate();

  // Column header.
  bool have_header = false;
  while (next_line(line, unterminated)) {
    std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    if (t != "t_s,gx,gy,gz,ax,ay,az") {
      throw_input_error(src, line_no,
                        fmt::format("expected the header 't_s,gx,gy,gz,ax,ay,az', found '{}'", t));
    }
    have_header = true;
    break;
  }
  if (!have_header) throw_input_error(src, line_no, "no column header and no samples");

  std::vector<double> flat;
  flat.reserve((text.size() - pos) / 10);
  const double dt_s = log.dt_s;
  double t_prev = 0.0;
  while (next_line(line, unterminated)) {
    std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    double v[7];
    int n = 0;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = t.find(',', start);
      const std::string_view tok =
          t.substr(start, comma == std::string_view::npos ? comma : comma - start);
      if (n >= 7) {
        throw_input_error(src, line_no, "more than 7 fields (expected t_s,gx,gy,gz,ax,ay,az)");
      }
      if (!parse_field(tok, v[n])) {
        throw_input_error(src, line_no,
                          fmt::format("field {} '{}' is not a finite number", n + 1, trim(tok)));
      }
      ++n;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (n != 7) {
      throw_input_error(src, line_no,
                        fmt::format("expected 7 fields, found {}{}", n,
                                    unterminated ? " (truncated last line)" : ""));
    }
    if (!log.t_s.empty()) {
      const double step = v[0] - t_prev;
      if (!(step > 0.0)) {
        throw_input_error(src, line_no,
                          fmt::format("time {} does not increase (previous {})", v[0], t_prev));
      }
      if (step > 1.5 * dt_s || step < 0.5 * dt_s) {
        throw_input_error(src, line_no,
                          fmt::format("time step {:.6g} s from {} is not dt_s={} (a gap or a "
                                      "wrong dt_s)",
                                      step, t_prev, dt_s));
      }
    }
    t_prev = v[0];
    log.t_s.push_back(v[0]);
    flat.insert(flat.end(), v + 1, v + 7);
  }
  if (log.t_s.empty()) throw_input_error(src, line_no, "no samples after the header");
  const auto n = static_cast<Eigen::Index>(log.t_s.size());
  const Eigen::Map<const Eigen::Matrix<double, 6, Eigen::Dynamic>> m(flat.data(), 6, n);
  log.gyro = m.topRows<3>();
  log.accel = m.bottomRows<3>();
  return log;
}

void write_imu_csv(const std::filesystem::path& path, const RawImuLog& log, bool force) {
  log.validate();
  check_output_path(path, force);
  std::filesystem::path tmp = path;
  tmp += ".tmp-fogcal";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw_input_error(path.string(), 0, "cannot be written");
  fmt::memory_buffer buf;
  auto out = std::back_inserter(buf);
  fmt::format_to(out, "{} version=1 kind={} gyro_unit={} accel_unit={} dt_s={}", kMagic,
                 to_string(log.kind), to_string(log.gyro_unit), to_string(log.accel_unit),
                 log.dt_s);
  if (log.pos0) {
    fmt::format_to(out, " lat_deg={:.12g} lon_deg={:.12g} h_m={:.6g}", log.pos0->lat_deg(),
                   log.pos0->lon_deg(), log.pos0->h_m);
  }
  if (log.att0) {
    fmt::format_to(out, " roll_deg={:.12g} pitch_deg={:.12g} yaw_deg={:.12g}", log.att0->roll_deg,
                   log.att0->pitch_deg, log.att0->yaw_deg);
  }
  if (log.vel0_enu) {
    fmt::format_to(out, " ve_mps={:.12g} vn_mps={:.12g} vu_mps={:.12g}", log.vel0_enu->x(),
                   log.vel0_enu->y(), log.vel0_enu->z());
  }
  fmt::format_to(out, "\n# body frame Right-Forward-Up; t_s = end of each sample interval\n");
  fmt::format_to(out, "t_s,gx,gy,gz,ax,ay,az\n");
  bool ok = true;
  for (std::size_t k = 0; k < log.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    fmt::format_to(out, "{:.10g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g},{:.12g}\n", log.t_s[k],
                   log.gyro(0, c), log.gyro(1, c), log.gyro(2, c), log.accel(0, c), log.accel(1, c),
                   log.accel(2, c));
    if (buf.size() > (1u << 20)) {
      ok = ok && std::fwrite(buf.data(), 1, buf.size(), f) == buf.size();
      buf.clear();
    }
  }
  ok = ok && std::fwrite(buf.data(), 1, buf.size(), f) == buf.size();
  ok = (std::fclose(f) == 0) && ok;
  std::error_code ec;
  if (!ok) {
    std::filesystem::remove(tmp, ec);
    throw_input_error(path.string(), 0, "write failed");
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw_input_error(path.string(), 0, "cannot be renamed into place");
  }
}

RawImuLog raw_from_imu_log(const ImuLog& log) {
  RawImuLog r;
  r.kind = ImuKind::increment;
  r.gyro_unit = GyroUnit::rad;
  r.accel_unit = AccelUnit::mps;
  r.dt_s = log.dt_s;
  r.t_s = log.t_s;
  r.gyro = log.dtheta_rad;
  if (log.has_accel()) {
    r.accel = log.dv_mps;
  } else {
    r.accel = Eigen::Matrix3Xd::Zero(3, log.dtheta_rad.cols());
  }
  r.source = log.source;
  r.pos0 = log.pos0;
  r.att0 = log.att0;
  r.vel0_enu = log.vel0_enu;
  return r;
}

}  // namespace fogcal
