#include "fogcal/io/reference_csv.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "io/detail/csv_reader.hpp"

namespace fogcal {

TrajectoryLog read_reference_csv(const std::filesystem::path& path) {
  io::detail::CsvReader tab(
      path, {"lat_deg", "lon_deg", "h_m"},
      {"t", "t_s", "ve_mps", "vn_mps", "vu_mps", "roll_deg", "pitch_deg", "yaw_deg"});
  if (tab.has("t_s") == tab.has("t")) tab.fail("expected one time column, 't_s' (or 't')");
  const int ct = tab.has("t_s") ? tab.column("t_s") : tab.column("t");
  const int clat = tab.column("lat_deg");
  const int clon = tab.column("lon_deg");
  const int ch = tab.column("h_m");
  const int cv[3] = {tab.column("ve_mps"), tab.column("vn_mps"), tab.column("vu_mps")};
  const int ca[3] = {tab.column("roll_deg"), tab.column("pitch_deg"), tab.column("yaw_deg")};
  const int nv = (cv[0] >= 0) + (cv[1] >= 0) + (cv[2] >= 0);
  const int na = (ca[0] >= 0) + (ca[1] >= 0) + (ca[2] >= 0);
  if (nv != 0 && nv != 3) tab.fail("ve_mps, vn_mps, vu_mps go together");
  if (na != 0 && na != 3) tab.fail("roll_deg, pitch_deg, yaw_deg go together");
  TrajectoryLog log(tab.source(), nv == 3, na == 3);
  while (tab.next()) {
    TrajectoryPoint p;
    p.t_s = tab.number(ct);
    if (!log.empty() && !(p.t_s > log.back().t_s)) {
      tab.fail_at(ct,
                  fmt::format("time {} does not increase (previous {})", p.t_s, log.back().t_s));
    }
    const double lat = tab.number(clat);
    if (std::abs(lat) > 90.0) tab.fail_at(clat, fmt::format("lat_deg {} outside [-90, 90]", lat));
    p.pos = Geodetic::from_degrees(lat, tab.number(clon), tab.number(ch));
    if (nv == 3) p.vel_enu_mps = {tab.number(cv[0]), tab.number(cv[1]), tab.number(cv[2])};
    if (na == 3) p.attitude = {tab.number(ca[0]), tab.number(ca[1]), tab.number(ca[2])};
    log.append(p);
  }
  if (log.empty()) tab.fail("header but no data rows");
  return log;
}

namespace {

void header_line(std::string& out, bool velocity, bool attitude) {
  out += "t_s,lat_deg,lon_deg,h_m";
  if (velocity) out += ",ve_mps,vn_mps,vu_mps";
  if (attitude) out += ",roll_deg,pitch_deg,yaw_deg";
  out += "\n";
}

void point_line(std::string& out, const TrajectoryPoint& p, bool velocity, bool attitude) {
  auto it = std::back_inserter(out);
  fmt::format_to(it, "{:.10g},{:.12f},{:.12f},{:.6f}", p.t_s, p.pos.lat_deg(), p.pos.lon_deg(),
                 p.pos.h_m);
  if (velocity) {
    const auto& v = p.vel_enu_mps;
    fmt::format_to(it, ",{:.9f},{:.9f},{:.9f}", v.x(), v.y(), v.z());
  }
  if (attitude) {
    const auto& a = p.attitude;
    fmt::format_to(it, ",{:.9f},{:.9f},{:.9f}", a.roll_deg, a.pitch_deg, a.yaw_deg);
  }
  out += "\n";
}

}  // namespace

std::string reference_csv_text(const TrajectoryLog& log) {
  std::string out;
  header_line(out, log.has_velocity(), log.has_attitude());
  for (const TrajectoryPoint& p : log.points()) {
    point_line(out, p, log.has_velocity(), log.has_attitude());
  }
  return out;
}

void write_reference_csv(const std::filesystem::path& path, const TrajectoryLog& log, bool force) {
  write_text_file(path, reference_csv_text(log), force);
}

ReferenceCsvWriter::ReferenceCsvWriter(const std::filesystem::path& path, bool force,
                                       bool has_velocity, bool has_attitude)
    : out_(path, force), velocity_(has_velocity), attitude_(has_attitude) {
  header_line(line_, velocity_, attitude_);
  out_.write(line_);
}

void ReferenceCsvWriter::write(const TrajectoryPoint& p) {
  line_.clear();
  point_line(line_, p, velocity_, attitude_);
  out_.write(line_);
}

void ReferenceCsvWriter::commit() {
  out_.commit();
}

}  // namespace fogcal
