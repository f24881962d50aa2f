#include "fogcal/report/nav_figures.hpp"

#include <cmath>

#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal::report {

Figure position_error_figure(const std::vector<std::string>& names,
                             const std::vector<const nav::PositionErrors*>& errors) {
  Figure f;
  f.title = "Positioning error (paper eq. 15)";
  f.xlabel = "time (h)";
  f.ylabel = "positioning error (nmi)";
  for (std::size_t i = 0; i < errors.size(); ++i) {
    Series s;
    s.name = i < names.size() ? names[i] : "run";
    const nav::PositionErrors& e = *errors[i];
    for (std::size_t k = 0; k < e.t_s.size(); ++k) {
      s.x.push_back(e.t_s[k] / units::kHour);
      s.y.push_back(e.horizontal_m[k] / units::kNauticalMile);
    }
    f.series.push_back(std::move(s));
  }
  return f;
}

Figure trajectory_figure(const std::vector<std::string>& names,
                         const std::vector<const TrajectoryLog*>& runs,
                         const TrajectoryLog* reference, const Geodetic& origin) {
  Figure f;
  f.title = "Trajectory";
  f.xlabel = "East (m)";
  f.ylabel = "North (m)";
  f.equal_axes = true;
  const double c = std::cos(origin.lat_rad);
  auto add = [&](const TrajectoryLog& log, std::string name) {
    Series s;
    s.name = std::move(name);
    for (const auto& p : log.points()) {
      s.x.push_back(wgs84::kA * (p.pos.lon_rad - origin.lon_rad) * c);
      s.y.push_back(wgs84::kA * (p.pos.lat_rad - origin.lat_rad));
    }
    f.series.push_back(std::move(s));
  };
  if (reference != nullptr && !reference->empty()) add(*reference, "reference");
  for (std::size_t i = 0; i < runs.size(); ++i) add(*runs[i], i < names.size() ? names[i] : "run");
  return f;
}

}  // namespace fogcal::report
