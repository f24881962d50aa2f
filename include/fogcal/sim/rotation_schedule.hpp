/// @file
/// A hand-rotated multi-position schedule (spec/full-imu.md) and its exact ideal increments:
/// static dwells at a sequence of attitudes, joined by single-axis turns.
///
/// Turn k takes the body from C_k = C_b^n of dwell k to C_{k+1} about the fixed body axis e
/// (body frame of dwell k) of the relative rotation C_k^T C_{k+1} = R(e, theta):
///   C_b^n(tau) = C_k R(e, alpha(tau)),  0 <= tau <= T,  alpha(T) = theta.
/// Rate profile: cosine ramps of `ramp_s` up to a peak rate w and down again,
///   alpha'(tau) = w (1 - cos(pi tau / r)) / 2 on the ramps, w in between,
/// so T = |theta| / w + r; rate and angular acceleration start and stop at zero (a hand turn).
/// The peak rate of each turn is drawn uniformly in [min_rate_dps, max_rate_dps] from the seed.
/// A turn occupies whole samples: it starts with a sample interval and the body rests for the
/// rest of its last one.
///
/// The sensors see (body = accelerometer frame, static site, no lever arm)
///   w_ib^b(t) = alpha'(tau) e + R(e, alpha)^T C_k^T w_ie^n,   f^b(t) = R(e, alpha)^T C_k^T g_up
/// with g_up = (0, 0, gamma(L, h)) (WGS-84 normal gravity). Over each sample interval the turn
/// term integrates in closed form (alpha(t1) - alpha(t0)); with Rodrigues' formula
/// R^T = I - sin(a) [e x] + (1 - cos(a)) [e x]^2 the Earth-rate and gravity terms reduce to the
/// scalar integrals of sin(alpha) and cos(alpha), taken by composite Simpson's rule over 8
/// sub-intervals (error far below 1e-15 rad per sample for rates up to 90 deg/s at 100 Hz).
/// Dwells are exact: w dt and f dt.
///
/// Default schedule: the 24 orientations of a cube (6 faces up x 4 headings) visited once each
/// by 90 deg turns about body axes, tilting turns preferred (a turn about the vertical leaves the
/// gravity direction unchanged and teaches the calibration less).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fogcal/geo/attitude.hpp"
#include "fogcal/geo/geodetic.hpp"

namespace fogcal {

struct RotationScheduleOptions {
  /// Dwell attitudes in visiting order; empty = the 24-attitude cube tour (cube_tour()).
  std::vector<Attitude> attitudes;
  Geodetic site = Geodetic::from_degrees(45.7, 126.6, 0.0);
  double dwell_s = 300.0;
  double rate_hz = 100.0;
  double min_rate_dps = 10.0;  ///< peak turn rates are drawn in [min, max]
  double max_rate_dps = 90.0;
  double ramp_s = 1.0;  ///< cosine ramp at both ends of a turn (shortened for short turns)
  std::uint64_t seed = 1;
  void validate() const;  ///< OptionError naming the field
};

struct Turn {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit, body frame of the dwell it leaves
  double angle_rad = 0.0;                           ///< >= 0 about `axis`
  double peak_rate_rad_s = 0.0;
  double ramp_s = 0.0;
  double duration_s() const;  ///< of the motion, |angle| / peak + ramp
  /// The turn angle at tau s after its start (0 before, angle_rad after).
  double angle_at(double tau_s) const;
};

struct RotationSchedule {
  std::vector<Eigen::Matrix3d> c_bn;     ///< per dwell, in order
  std::vector<Attitude> attitudes;       ///< the same as Euler angles
  std::vector<Turn> turns;               ///< turns[k] joins dwell k to dwell k + 1
  std::vector<std::size_t> dwell_start;  ///< first sample of each dwell
  std::vector<std::size_t> turn_start;   ///< first sample of each turn
  std::size_t dwell_samples = 0;         ///< samples per dwell
  std::size_t total_samples = 0;
  Geodetic site;
  double rate_hz = 100.0;

  double dt_s() const { return 1.0 / rate_hz; }
  int dwells() const { return static_cast<int>(c_bn.size()); }
  /// Ideal increments of sample i, the interval (i dt, (i+1) dt]: angle (rad) and velocity (m/s),
  /// body frame. `dwell` is set to the dwell index, or -1 during a turn.
  void increments(std::size_t i, Eigen::Vector3d& dtheta_rad, Eigen::Vector3d& dv_mps,
                  int& dwell) const;
  /// C_b^n at the end of sample i.
  Eigen::Matrix3d attitude_after(std::size_t i) const;
};

/// The schedule of `options` (turns between consecutive attitudes, rates drawn from the seed).
RotationSchedule make_rotation_schedule(const RotationScheduleOptions& options);

/// The 24 cube attitudes ordered so that consecutive ones differ by one 90 deg turn about a body
/// axis (a Hamiltonian path of the cube group, tilting turns first), starting level, heading 0.
std::vector<Eigen::Matrix3d> cube_tour();

}  // namespace fogcal
