#include "fogcal/io/psins_imu.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal {

namespace {

// Splits a whitespace-separated line into finite doubles; false on a non-numeric token.
bool parse_numbers(std::string_view line, std::vector<double>& out, std::string& bad) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() &&
           (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == ','))
      ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r' &&
           line[j] != ',')
      ++j;
    std::string_view tok = line.substr(i, j - i);
    if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
    double v = 0.0;
    auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec != std::errc() || p != tok.data() + tok.size() || !std::isfinite(v)) {
      bad = std::string(line.substr(i, j - i));
      return false;
    }
    out.push_back(v);
    i = j;
  }
  return true;
}

}  // namespace

ImuLog read_psins_imu(const std::filesystem::path& path) {
  const std::string text = read_text_file(path);
  const std::string src = path.string();
  ImuLog log;
  log.source = src;
  std::vector<double> v;
  std::string bad;
  std::vector<std::array<double, 6>> rows;
  rows.reserve(text.size() / 16);
  double head[3][6] = {};
  int header_rows = 0;
  long line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    const bool last_unterminated = nl == std::string::npos;
    if (last_unterminated) nl = text.size();
    std::string_view line(text.data() + pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '%') continue;
    if (!parse_numbers(line, v, bad)) {
      throw_input_error(src, line_no, fmt::format("expected numbers, found '{}'", bad));
    }
    if (v.size() != 6) {
      throw_input_error(src, line_no,
                        fmt::format("expected 6 fields, found {}{}", v.size(),
                                    last_unterminated ? " (truncated last line)" : ""));
    }
    if (header_rows < 3) {
      for (int i = 0; i < 6; ++i) head[header_rows][i] = v[static_cast<std::size_t>(i)];
      ++header_rows;
      continue;
    }
    rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5]});
  }
  if (header_rows < 3) {
    throw_input_error(src, 0,
                      fmt::format("PSINS header incomplete: {} of 3 header rows", header_rows));
  }
  const double dt_ms = head[1][4];
  const double g = head[1][5];
  if (!(dt_ms > 0.0))
    throw_input_error(src, 0, fmt::format("sampling interval must be > 0 ms, got {}", dt_ms));
  if (!(g > 9.0 && g < 10.5))
    throw_input_error(src, 0, fmt::format("gravity {} m/s^2 is implausible", g));
  for (int i = 0; i < 6; ++i) {
    if (!(head[2][i] > 0.0))
      throw_input_error(src, 0, "scale factors (3rd header row) must be > 0");
  }
  if (rows.empty()) throw_input_error(src, line_no, "no samples after the header");
  log.dt_s = dt_ms * 1e-3;
  // Header row 1 is pitch, roll, yaw (PSINS order).
  log.att0 = Attitude{head[0][1], head[0][0], head[0][2]};
  log.vel0_enu = Eigen::Vector3d(head[0][3], head[0][4], head[0][5]);
  log.pos0 = Geodetic::from_degrees(head[1][0], head[1][1], head[1][2]);
  log.gravity_mps2 = g;
  const double t0 = head[1][3];
  const auto n = static_cast<Eigen::Index>(rows.size());
  log.t_s.resize(rows.size());
  log.dtheta_rad.resize(3, n);
  log.dv_mps.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto& r = rows[static_cast<std::size_t>(k)];
    log.t_s[static_cast<std::size_t>(k)] = t0 + static_cast<double>(k + 1) * log.dt_s;
    for (int i = 0; i < 3; ++i) {
      log.dtheta_rad(i, k) = r[static_cast<std::size_t>(i)] * head[2][i] * units::kArcsec;
      log.dv_mps(i, k) = r[static_cast<std::size_t>(i + 3)] * head[2][i + 3] * 1e-6 * g;
    }
  }
  return log;
}

void write_psins_imu(const std::filesystem::path& path, const ImuLog& log, bool force) {
  const double g = log.gravity_mps2.value_or(9.780327);
  const double gs = 0.1, as = 125.0;
  const Attitude att = log.att0.value_or(Attitude{});
  const Eigen::Vector3d vel = log.vel0_enu.value_or(Eigen::Vector3d::Zero());
  const Geodetic pos = log.pos0.value_or(Geodetic{});
  std::string out = "% PSINS-format IMU log written by fogcal\n";
  out += fmt::format("{:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f}\n", att.pitch_deg, att.roll_deg,
                     att.yaw_deg, vel[0], vel[1], vel[2]);
  const double t0 = log.t_s.empty() ? 0.0 : log.t_s.front() - log.dt_s;
  out += fmt::format("{:.8f} {:.8f} {:.3f} {:.8f} {:.8f} {:.6f}\n", pos.lat_deg(), pos.lon_deg(),
                     pos.h_m, t0, log.dt_s * 1e3, g);
  out += fmt::format("{} {} {} {} {} {}\n", gs, gs, gs, as, as, as);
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
    out += fmt::format("{} {} {} {} {} {}\n", c[0], c[1], c[2], c[3], c[4], c[5]);
  }
  write_text_file(path, out, force);
}

}  // namespace fogcal
