#include "fogcal/sim/rotation_schedule.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/rotation.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal {

namespace {

constexpr int kSimpsonIntervals = 8;

// Angle of a cosine ramp of length r up to rate w, tau in [0, r].
double ramp_angle(double w, double r, double tau) {
  return w * (0.5 * tau - r / (2.0 * units::kPi) * std::sin(units::kPi * tau / r));
}

// A Hamiltonian path of the cube group under 90 deg body-axis turns, by depth-first search.
using CubeMatrix = Eigen::Matrix3i;

CubeMatrix quarter_turn(int axis, int sign) {
  CubeMatrix r = CubeMatrix::Zero();
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  r(axis, axis) = 1;
  r(b, c) = -sign;
  r(c, b) = sign;
  return r;
}

// Depth first; candidate moves ordered: tilting turns (about a horizontal body axis) before
// turns about the vertical, then the (turn axis, up axis) pair used least so far, then the
// turn axis used least (so that every axis is turned about often and from both of the other
// axes up: a turn cannot see the part of its error about the vertical it starts from), then
// x, y, z and + before -.
struct TourCounts {
  std::array<int, 3> axis{};
  std::array<std::array<int, 3>, 3> pair{};  // [turn axis][up axis]
};

bool extend_tour(std::vector<CubeMatrix>& path, TourCounts& used) {
  if (path.size() == 24) return true;
  const CubeMatrix c = path.back();  // a copy: the recursion below grows `path`
  int up = 0;                        // the body axis pointing up or down
  for (int a = 0; a < 3; ++a) {
    if (c(2, a) != 0) up = a;
  }
  const auto ups = static_cast<std::size_t>(up);
  std::vector<std::array<int, 5>> moves;  // {vertical, pair used, axis used, axis, -sign}
  for (int axis = 0; axis < 3; ++axis) {
    const auto as = static_cast<std::size_t>(axis);
    for (int sign : {1, -1}) {
      moves.push_back({axis == up ? 1 : 0, used.pair[as][ups], used.axis[as], axis, -sign});
    }
  }
  std::sort(moves.begin(), moves.end());
  for (const auto& m : moves) {
    const CubeMatrix next = c * quarter_turn(m[3], -m[4]);
    if (std::find(path.begin(), path.end(), next) != path.end()) continue;
    const auto as = static_cast<std::size_t>(m[3]);
    path.push_back(next);
    ++used.axis[as];
    ++used.pair[as][ups];
    if (extend_tour(path, used)) return true;
    --used.axis[as];
    --used.pair[as][ups];
    path.pop_back();
  }
  return false;
}

}  // namespace

void RotationScheduleOptions::validate() const {
  require_in_range("site.lat_deg", site.lat_deg(), -89.9, 89.9);
  require_in_range("dwell_s", dwell_s, 1e-3, 1e6);
  require_in_range("rate_hz", rate_hz, 1.0, 1e5);
  const double n = dwell_s * rate_hz;
  if (std::abs(n - std::round(n)) > 1e-6 * std::max(1.0, n)) {
    throw_option_error("dwell_s", "must be a whole number of samples (dwell_s * rate_hz)");
  }
  require_in_range("min_rate_dps", min_rate_dps, 0.1, 2000.0);
  require_in_range("max_rate_dps", max_rate_dps, min_rate_dps, 2000.0);
  require_in_range("ramp_s", ramp_s, 0.0, 100.0);
  if (!attitudes.empty() && attitudes.size() < 2) {
    throw_option_error("attitudes", "a schedule needs at least 2 attitudes");
  }
}

double Turn::duration_s() const {
  return peak_rate_rad_s > 0.0 ? angle_rad / peak_rate_rad_s + ramp_s : 0.0;
}

double Turn::angle_at(double tau) const {
  const double T = duration_s();
  if (tau <= 0.0) return 0.0;
  if (tau >= T) return angle_rad;
  const double w = peak_rate_rad_s, r = ramp_s;
  if (r > 0.0 && tau < r) return ramp_angle(w, r, tau);
  if (r > 0.0 && tau > T - r) return angle_rad - ramp_angle(w, r, T - tau);
  return w * (0.5 * r + (tau - r));
}

std::vector<Eigen::Matrix3d> cube_tour() {
  std::vector<CubeMatrix> path{CubeMatrix::Identity()};
  TourCounts used;
  extend_tour(path,
              used);  // always succeeds: the cube group has Hamiltonian paths of quarter turns
  std::vector<Eigen::Matrix3d> out;
  for (const CubeMatrix& c : path) out.push_back(c.cast<double>());
  return out;
}

RotationSchedule make_rotation_schedule(const RotationScheduleOptions& o) {
  o.validate();
  RotationSchedule s;
  s.site = o.site;
  s.rate_hz = o.rate_hz;
  if (o.attitudes.empty()) {
    s.c_bn = cube_tour();
    for (const auto& c : s.c_bn) s.attitudes.push_back(attitude_from_dcm(c));
  } else {
    s.attitudes = o.attitudes;
    for (const auto& a : o.attitudes) s.c_bn.push_back(dcm_from_attitude(a));
  }
  Rng rng(derive_seed(o.seed, 0x7u));
  std::uniform_real_distribution<double> rate(o.min_rate_dps, o.max_rate_dps);
  s.dwell_samples = static_cast<std::size_t>(std::llround(o.dwell_s * o.rate_hz));
  std::size_t at = 0;
  for (std::size_t k = 0; k < s.c_bn.size(); ++k) {
    s.dwell_start.push_back(at);
    at += s.dwell_samples;
    if (k + 1 == s.c_bn.size()) break;
    const Eigen::AngleAxisd aa(s.c_bn[k].transpose() * s.c_bn[k + 1]);
    if (aa.angle() < 1e-9) {
      throw_option_error("attitudes", fmt::format("attitudes {} and {} are the same: consecutive "
                                                  "dwells must differ by a turn",
                                                  k + 1, k + 2));
    }
    Turn t;
    t.axis = aa.axis();
    t.angle_rad = aa.angle();
    t.peak_rate_rad_s = rate(rng) * units::kDeg;
    t.ramp_s = std::min(o.ramp_s, t.angle_rad / t.peak_rate_rad_s);
    s.turns.push_back(t);
    s.turn_start.push_back(at);
    at += static_cast<std::size_t>(std::ceil(t.duration_s() * o.rate_hz - 1e-9));
  }
  s.total_samples = at;
  return s;
}

void RotationSchedule::increments(std::size_t i, Eigen::Vector3d& dtheta, Eigen::Vector3d& dv,
                                  int& dwell) const {
  const auto it = std::upper_bound(dwell_start.begin(), dwell_start.end(), i);
  const auto k = static_cast<std::size_t>(it - dwell_start.begin()) - 1;
  const double dt = dt_s();
  const Eigen::Matrix3d& c = c_bn[k];
  const Eigen::Vector3d w = c.transpose() * earth_rate_enu(site.lat_rad);
  const Eigen::Vector3d g = c.transpose() * Eigen::Vector3d(0.0, 0.0, normal_gravity(site));
  if (i < dwell_start[k] + dwell_samples) {
    dwell = static_cast<int>(k);
    dtheta = w * dt;
    dv = g * dt;
    return;
  }
  dwell = -1;
  const Turn& t = turns[k];
  const double tau0 = static_cast<double>(i - turn_start[k]) * dt;
  // Composite Simpson's rule for int sin(alpha) and int cos(alpha) over the interval.
  const double h = dt / kSimpsonIntervals;
  double si = 0.0, co = 0.0;
  for (int j = 0; j <= kSimpsonIntervals; ++j) {
    const double wgt = (j == 0 || j == kSimpsonIntervals) ? 1.0 : (j % 2 ? 4.0 : 2.0);
    const double a = t.angle_at(tau0 + j * h);
    si += wgt * std::sin(a);
    co += wgt * std::cos(a);
  }
  si *= h / 3.0;
  co *= h / 3.0;
  const Eigen::Matrix3d e = skew(t.axis);
  const Eigen::Matrix3d int_rt = dt * Eigen::Matrix3d::Identity() - si * e + (dt - co) * e * e;
  dtheta = (t.angle_at(tau0 + dt) - t.angle_at(tau0)) * t.axis + int_rt * w;
  dv = int_rt * g;
}

Eigen::Matrix3d RotationSchedule::attitude_after(std::size_t i) const {
  const auto it = std::upper_bound(dwell_start.begin(), dwell_start.end(), i);
  const auto k = static_cast<std::size_t>(it - dwell_start.begin()) - 1;
  if (i < dwell_start[k] + dwell_samples) return c_bn[k];
  const Turn& t = turns[k];
  const double tau = static_cast<double>(i + 1 - turn_start[k]) * dt_s();
  return c_bn[k] * Eigen::AngleAxisd(t.angle_at(tau), t.axis).toRotationMatrix();
}

}  // namespace fogcal
