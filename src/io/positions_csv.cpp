#include "fogcal/io/positions_csv.hpp"

#include <set>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/core/output_file.hpp"
#include "io/detail/csv_reader.hpp"

namespace fogcal {

namespace {

// Beyond these a mean output, a time or an angle is not a measurement, and the norms and
// residuals computed from it overflow (a 1e308 output made `inspect` print "norm": null).
constexpr double kMaxPositionOutput = 1e12;
constexpr double kMaxPositionTime = 1e10;  // s, ~300 years
constexpr double kMaxPositionAngle = 1e4;  // deg

}  // namespace

StaticPositions read_positions_csv(const std::filesystem::path& path) {
  io::detail::CsvReader t(path, {"position", "dwell_s", "Ngx", "Ngy", "Ngz"},
                          {"start_s", "roll_deg", "pitch_deg", "yaw_deg"});
  const int c_pos = t.column("position"), c_dwell = t.column("dwell_s");
  const int c_start = t.column("start_s");
  const int c_n[3] = {t.column("Ngx"), t.column("Ngy"), t.column("Ngz")};
  const int c_att[3] = {t.column("roll_deg"), t.column("pitch_deg"), t.column("yaw_deg")};
  const int att_cols = (c_att[0] >= 0) + (c_att[1] >= 0) + (c_att[2] >= 0);
  if (att_cols != 0 && att_cols != 3) t.fail("give all of roll_deg,pitch_deg,yaw_deg or none");
  StaticPositions p;
  if (att_cols == 3) p.attitudes.emplace();
  std::vector<Eigen::Vector3d> n;
  std::set<std::string, std::less<>> seen;
  while (t.next()) {
    const std::string_view label = t.field(c_pos);
    if (label.empty()) t.fail("column 'position': empty label");
    if (!seen.emplace(label).second) t.fail(fmt::format("position '{}' appears twice", label));
    p.labels.emplace_back(label);
    const double dwell = t.number(c_dwell, kMaxPositionTime);
    if (!(dwell > 0.0))
      t.fail_at(c_dwell, fmt::format("column 'dwell_s': must be > 0, got {}", dwell));
    p.dwell_s.push_back(dwell);
    if (c_start >= 0) p.start_s.push_back(t.number(c_start, kMaxPositionTime));
    n.emplace_back(t.number(c_n[0], kMaxPositionOutput), t.number(c_n[1], kMaxPositionOutput),
                   t.number(c_n[2], kMaxPositionOutput));
    if (p.attitudes) {
      p.attitudes->push_back({t.number(c_att[0], kMaxPositionAngle),
                              t.number(c_att[1], kMaxPositionAngle),
                              t.number(c_att[2], kMaxPositionAngle)});
    }
  }
  if (t.rows() == 0) t.fail("header but no data rows");
  p.N.resize(static_cast<Eigen::Index>(n.size()), 3);
  for (std::size_t k = 0; k < n.size(); ++k) p.N.row(static_cast<Eigen::Index>(k)) = n[k];
  if (c_start < 0) p.assume_back_to_back();
  p.check_consistent(t.source());
  if (p.size() < 9) {
    throw_input_error(t.source(), 0,
                      fmt::format("{} positions; at least 9 are needed to determine the 9 "
                                  "observable coefficient combinations",
                                  p.size()));
  }
  return p;
}

std::string positions_csv_text(const StaticPositions& p) {
  const bool timed = p.start_s.size() == p.dwell_s.size();
  std::string out = timed ? "position,start_s,dwell_s,Ngx,Ngy,Ngz" : "position,dwell_s,Ngx,Ngy,Ngz";
  if (p.attitudes) out += ",roll_deg,pitch_deg,yaw_deg";
  out += "\n";
  for (int k = 0; k < p.size(); ++k) {
    const auto ks = static_cast<std::size_t>(k);
    out += p.labels[ks];
    if (timed) out += fmt::format(",{:.17g}", p.start_s[ks]);
    out += fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g}", p.dwell_s[ks], p.N(k, 0), p.N(k, 1),
                       p.N(k, 2));
    if (p.attitudes) {
      const Attitude& a = (*p.attitudes)[ks];
      out += fmt::format(",{:.17g},{:.17g},{:.17g}", a.roll_deg, a.pitch_deg, a.yaw_deg);
    }
    out += "\n";
  }
  return out;
}

void write_positions_csv(const std::filesystem::path& path, const StaticPositions& positions,
                         bool force) {
  write_text_file(path, positions_csv_text(positions), force);
}

}  // namespace fogcal
