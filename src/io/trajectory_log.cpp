#include "fogcal/io/trajectory_log.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fogcal/core/error.hpp"

namespace fogcal {

namespace {

// Index i with t[i] <= t < t[i+1] (clamped) and the interpolation weight.
std::pair<std::size_t, double> bracket(const std::vector<TrajectoryPoint>& p, double t) {
  if (p.size() < 2 || t <= p.front().t_s) return {0, 0.0};
  if (t >= p.back().t_s) return {p.size() - 2, 1.0};
  const auto it = std::upper_bound(p.begin(), p.end(), t,
                                   [](double v, const TrajectoryPoint& q) { return v < q.t_s; });
  const std::size_t i = static_cast<std::size_t>(it - p.begin()) - 1;
  return {i, (t - p[i].t_s) / (p[i + 1].t_s - p[i].t_s)};
}

double wrap_deg(double a) {
  return a - 360.0 * std::round(a / 360.0);
}

}  // namespace

void TrajectoryLog::append(const TrajectoryPoint& p) {
  if (!points_.empty() && !(p.t_s > points_.back().t_s)) {
    throw_input_error(
        source_, 0,
        fmt::format("time {} does not increase (previous {})", p.t_s, points_.back().t_s));
  }
  points_.push_back(p);
}

Geodetic TrajectoryLog::position_at(double t) const {
  if (points_.size() == 1) return points_[0].pos;
  const auto [i, w] = bracket(points_, t);
  const Geodetic& a = points_[i].pos;
  const Geodetic& b = points_[i + 1].pos;
  return {a.lat_rad + w * (b.lat_rad - a.lat_rad), a.lon_rad + w * (b.lon_rad - a.lon_rad),
          a.h_m + w * (b.h_m - a.h_m)};
}

Eigen::Vector3d TrajectoryLog::velocity_at(double t) const {
  if (points_.size() == 1) return points_[0].vel_enu_mps;
  const auto [i, w] = bracket(points_, t);
  return (1.0 - w) * points_[i].vel_enu_mps + w * points_[i + 1].vel_enu_mps;
}

Attitude TrajectoryLog::attitude_at(double t) const {
  if (points_.size() == 1) return points_[0].attitude;
  const auto [i, w] = bracket(points_, t);
  const Attitude& a = points_[i].attitude;
  const Attitude& b = points_[i + 1].attitude;
  // A copy: clang before 16 cannot capture a structured binding.
  auto lerp = [f = w](double x0, double x1) { return x0 + f * wrap_deg(x1 - x0); };
  return Attitude{lerp(a.roll_deg, b.roll_deg), lerp(a.pitch_deg, b.pitch_deg),
                  wrap_deg(lerp(a.yaw_deg, b.yaw_deg))};
}

}  // namespace fogcal
