/// @file
/// The one place where datasheet noise figures become the unit-agnostic coefficients of
/// `NoiseTerms` (noise_terms.hpp) and back.
///
/// `NoiseTerms` works in a "rate unit" u and seconds: Q in u*s, N in u*sqrt(s), B in u, K in
/// u/sqrt(s), R in u/s, so that the Allan variance of eq. (C.1) below is in u^2 with tau in s.
///
/// Gyro, u = deg/h (IEEE Std 952-1997 Annex C):
///   N [(deg/h)*sqrt(s)] = 60 * ARW [deg/sqrt(h)]      (angle variance ARW^2*t_h = N^2*t_s/3600^2)
///   K [(deg/h)/sqrt(s)] = RRW [(deg/h)/sqrt(h)] / 60  (rate variance RRW^2*t_h = K^2*t_s)
///   Q [(deg/h)*s]       = Q [arcsec]                  (1 (deg/h)*s = 1/3600 deg = 1 arcsec)
///   R [(deg/h)/s]       = ramp [(deg/h)/h] / 3600
///   B [deg/h]           = B [deg/h]
///
/// Accelerometer, u = m/s^2 (IEEE Std 1293), 1 ug = 9.80665e-6 m/s^2:
///   N [(m/s^2)*sqrt(s)] = VRW [ug/sqrt(Hz)] * 1 ug    (ug/sqrt(Hz) = ug*sqrt(s))
///   B [m/s^2] = B [ug] * 1 ug;  K = RRW [ug/sqrt(s)] * 1 ug;
///   Q [(m/s^2)*s] = Q [ug*s] * 1 ug;  R [(m/s^2)/s] = ramp [ug/s] * 1 ug.
#pragma once

#include "fogcal/geo/units.hpp"

namespace fogcal::noise::datasheet {

inline constexpr double kMicroG = fogcal::units::kMicroG;  ///< one micro-g in m/s^2
inline constexpr double kSecondsPerHour = fogcal::units::kHour;

// Gyro (u = deg/h).
constexpr double white_from_arw_deg_rth(double arw_deg_rth) {
  return 60.0 * arw_deg_rth;
}
constexpr double arw_deg_rth_from_white(double white) {
  return white / 60.0;
}
constexpr double random_walk_from_rrw_dph_rth(double rrw_dph_rth) {
  return rrw_dph_rth / 60.0;
}
constexpr double rrw_dph_rth_from_random_walk(double random_walk) {
  return 60.0 * random_walk;
}
constexpr double quantisation_from_arcsec(double q_arcsec) {
  return q_arcsec;
}
constexpr double arcsec_from_quantisation(double quantisation) {
  return quantisation;
}
constexpr double ramp_from_dph_per_h(double ramp_dph_per_h) {
  return ramp_dph_per_h / kSecondsPerHour;
}
constexpr double dph_per_h_from_ramp(double ramp) {
  return ramp * kSecondsPerHour;
}

// Accelerometer (u = m/s^2): every figure is in micro-g based units.
constexpr double white_from_vrw_ug_rthz(double vrw_ug_rthz) {
  return vrw_ug_rthz * kMicroG;
}
constexpr double vrw_ug_rthz_from_white(double white) {
  return white / kMicroG;
}
constexpr double accel_from_ug(double ug_based) {
  return ug_based * kMicroG;
}
constexpr double ug_from_accel(double accel) {
  return accel / kMicroG;
}

}  // namespace fogcal::noise::datasheet
