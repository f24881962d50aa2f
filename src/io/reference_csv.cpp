#include "fogcal/io/reference_csv.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "fogcal/io/csv_reader.hpp"

namespace fogcal {

TrajectoryLog read_reference_csv(const std::filesystem::path& path) {
  const CsvTable tab =
      read_csv(path, {"lat_deg", "lon_deg", "h_m"},
               {"t", "t_s", "ve_mps", "vn_mps", "vu_mps", "roll_deg", "pitch_deg", "yaw_deg"});
  const int ct = tab.column("t_s") >= 0 ? tab.column("t_s") : tab.column("t");
  if (ct < 0 || (tab.column("t_s") >= 0 && tab.column("t") >= 0)) {
    throw_input_error(tab.source, 1, "expected one time column, 't_s' (or 't')");
  }
  const int clat = tab.column("lat_deg");
  const int clon = tab.column("lon_deg");
  const int ch = tab.column("h_m");
  const int cv[3] = {tab.column("ve_mps"), tab.column("vn_mps"), tab.column("vu_mps")};
  const int ca[3] = {tab.column("roll_deg"), tab.column("pitch_deg"), tab.column("yaw_deg")};
  const int nv = (cv[0] >= 0) + (cv[1] >= 0) + (cv[2] >= 0);
  const int na = (ca[0] >= 0) + (ca[1] >= 0) + (ca[2] >= 0);
  if (nv != 0 && nv != 3) throw_input_error(tab.source, 1, "ve_mps, vn_mps, vu_mps go together");
  if (na != 0 && na != 3) {
    throw_input_error(tab.source, 1, "roll_deg, pitch_deg, yaw_deg go together");
  }
  TrajectoryLog log(tab.source, nv == 3, na == 3);
  log.reserve(tab.rows.size());
  for (std::size_t r = 0; r < tab.rows.size(); ++r) {
    TrajectoryPoint p;
    p.t_s = tab.number(r, ct);
    if (!log.empty() && !(p.t_s > log.back().t_s)) {
      throw_input_error(
          tab.source, tab.line[r],
          fmt::format("time {} does not increase (previous {})", p.t_s, log.back().t_s));
    }
    const double lat = tab.number(r, clat);
    if (std::abs(lat) > 90.0) {
      throw_input_error(tab.source, tab.line[r], fmt::format("lat_deg {} outside [-90, 90]", lat));
    }
    p.pos = Geodetic::from_degrees(lat, tab.number(r, clon), tab.number(r, ch));
    if (nv == 3) p.vel_enu_mps = {tab.number(r, cv[0]), tab.number(r, cv[1]), tab.number(r, cv[2])};
    if (na == 3) p.attitude = {tab.number(r, ca[0]), tab.number(r, ca[1]), tab.number(r, ca[2])};
    log.append(p);
  }
  return log;
}

std::string reference_csv_text(const TrajectoryLog& log) {
  fmt::memory_buffer buf;
  auto out = std::back_inserter(buf);
  fmt::format_to(out, "t_s,lat_deg,lon_deg,h_m");
  if (log.has_velocity()) fmt::format_to(out, ",ve_mps,vn_mps,vu_mps");
  if (log.has_attitude()) fmt::format_to(out, ",roll_deg,pitch_deg,yaw_deg");
  fmt::format_to(out, "\n");
  for (const TrajectoryPoint& p : log.points()) {
    fmt::format_to(out, "{:.10g},{:.12f},{:.12f},{:.6f}", p.t_s, p.pos.lat_deg(), p.pos.lon_deg(),
                   p.pos.h_m);
    if (log.has_velocity()) {
      const auto& v = p.vel_enu_mps;
      fmt::format_to(out, ",{:.9f},{:.9f},{:.9f}", v.x(), v.y(), v.z());
    }
    if (log.has_attitude()) {
      const auto& a = p.attitude;
      fmt::format_to(out, ",{:.9f},{:.9f},{:.9f}", a.roll_deg, a.pitch_deg, a.yaw_deg);
    }
    fmt::format_to(out, "\n");
  }
  return fmt::to_string(buf);
}

void write_reference_csv(const std::filesystem::path& path, const TrajectoryLog& log, bool force) {
  write_text_file(path, reference_csv_text(log), force);
}

}  // namespace fogcal
