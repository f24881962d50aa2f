#include "fogcal/nav/metrics.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal::nav {

namespace {

void finish(PositionErrors& e) {
  double ss = 0.0;
  for (double h : e.horizontal_m) {
    e.max_m = std::max(e.max_m, h);
    ss += h * h;
  }
  if (!e.horizontal_m.empty()) {
    e.rms_m = std::sqrt(ss / static_cast<double>(e.horizontal_m.size()));
    e.final_m = e.horizontal_m.back();
    e.final_north_m = e.north_m.back();
    e.final_east_m = e.east_m.back();
  }
}

void push(PositionErrors& e, double t, const Geodetic& ref, const Geodetic& p) {
  const double dlat = p.lat_rad - ref.lat_rad;
  double dlon = p.lon_rad - ref.lon_rad;
  dlon -= 2.0 * units::kPi * std::round(dlon / (2.0 * units::kPi));
  const double n = wgs84::kA * dlat;
  const double east = wgs84::kA * dlon * std::cos(p.lat_rad);
  e.t_s.push_back(t);
  e.north_m.push_back(n);
  e.east_m.push_back(east);
  e.horizontal_m.push_back(std::hypot(n, east));
}

}  // namespace

double positioning_error_m(const Geodetic& reference, const Geodetic& p) {
  PositionErrors e;
  push(e, 0.0, reference, p);
  return e.horizontal_m[0];
}

PositionErrors position_errors(const TrajectoryLog& nav, const Geodetic& origin) {
  PositionErrors e;
  for (const auto& p : nav.points()) push(e, p.t_s, origin, p.pos);
  finish(e);
  return e;
}

PositionErrors position_errors(const TrajectoryLog& nav, const TrajectoryLog& ref) {
  PositionErrors e;
  if (ref.empty()) return e;
  const double t0 = ref.front().t_s - 1e-9;
  const double t1 = ref.back().t_s + 1e-9;
  for (const auto& p : nav.points()) {
    if (p.t_s < t0 || p.t_s > t1) continue;
    push(e, p.t_s, ref.position_at(p.t_s), p.pos);
  }
  if (e.t_s.empty() && !nav.empty()) {
    // A reference in another time base would otherwise report a silent 0 m error.
    throw_input_error(
        ref.source(), 0,
        fmt::format("reference covers t = {} .. {} s but the navigation runs t = {} .. "
                    "{} s: no common time, errors cannot be computed",
                    ref.front().t_s, ref.back().t_s, nav.front().t_s, nav.back().t_s));
  }
  finish(e);
  return e;
}

}  // namespace fogcal::nav
