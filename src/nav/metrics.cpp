#include "fogcal/nav/metrics.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal::nav {

void PositionErrorSeries::add(double t, const Geodetic& ref, const Geodetic& p) {
  const double dlat = p.lat_rad - ref.lat_rad;
  double dlon = p.lon_rad - ref.lon_rad;
  dlon -= 2.0 * units::kPi * std::round(dlon / (2.0 * units::kPi));
  const double n = wgs84::kA * dlat;
  const double east = wgs84::kA * dlon * std::cos(p.lat_rad);
  const double h = std::hypot(n, east);
  e_.max_m = std::max(e_.max_m, h);
  ss_ += h * h;
  last_kept_ = count_ % stride_ == 0;
  if (last_kept_) keep(t, n, east, h);
  last_[0] = t;
  last_[1] = n;
  last_[2] = east;
  last_[3] = h;
  ++count_;
}

void PositionErrorSeries::keep(double t, double n, double e, double h) {
  if (e_.t_s.size() == kMaxPoints) {
    // Thin by two: keep the points whose index is a multiple of the doubled stride.
    auto halve = [](std::vector<double>& v) {
      std::size_t j = 0;
      for (std::size_t i = 0; i < v.size(); i += 2) v[j++] = v[i];
      v.resize(j);
    };
    halve(e_.t_s);
    halve(e_.north_m);
    halve(e_.east_m);
    halve(e_.horizontal_m);
    stride_ *= 2;
    if (count_ % stride_ != 0) {
      last_kept_ = false;
      return;
    }
  }
  e_.t_s.push_back(t);
  e_.north_m.push_back(n);
  e_.east_m.push_back(e);
  e_.horizontal_m.push_back(h);
}

PositionErrors PositionErrorSeries::finish() {
  if (count_ > 0) {
    if (!last_kept_) {
      e_.t_s.push_back(last_[0]);
      e_.north_m.push_back(last_[1]);
      e_.east_m.push_back(last_[2]);
      e_.horizontal_m.push_back(last_[3]);
    }
    e_.rms_m = std::sqrt(ss_ / static_cast<double>(count_));
    e_.final_m = last_[3];
    e_.final_north_m = last_[1];
    e_.final_east_m = last_[2];
  }
  return std::move(e_);
}

double positioning_error_m(const Geodetic& reference, const Geodetic& p) {
  PositionErrorSeries s;
  s.add(0.0, reference, p);
  return s.finish().horizontal_m[0];
}

PositionErrors position_errors(const TrajectoryLog& nav, const Geodetic& origin) {
  PositionErrorSeries s;
  for (const auto& p : nav.points()) s.add(p.t_s, origin, p.pos);
  return s.finish();
}

PositionErrors position_errors(const TrajectoryLog& nav, const TrajectoryLog& ref) {
  if (ref.empty()) return {};
  PositionErrorSeries s;
  const double t0 = ref.front().t_s - 1e-9;
  const double t1 = ref.back().t_s + 1e-9;
  for (const auto& p : nav.points()) {
    if (p.t_s < t0 || p.t_s > t1) continue;
    s.add(p.t_s, ref.position_at(p.t_s), p.pos);
  }
  if (s.empty() && !nav.empty()) {
    // A reference in another time base would otherwise report a silent 0 m error.
    throw_input_error(
        ref.source(), 0,
        fmt::format("reference covers t = {} .. {} s but the navigation runs t = {} .. "
                    "{} s: no common time, errors cannot be computed",
                    ref.front().t_s, ref.back().t_s, nav.front().t_s, nav.back().t_s));
  }
  return s.finish();
}

}  // namespace fogcal::nav
