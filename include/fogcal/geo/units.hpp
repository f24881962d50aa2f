/// @file
/// Unit conversions, defined once. Inside the library SI is used (rad, rad/s, s, m) unless a
/// name says otherwise (`_dph` = degrees per hour, `_deg`, `_deg_rth` = deg/sqrt(h), `_ug` =
/// micro-g). The FOG coefficients keep the paper's units: K in output units per deg/h, w0 in
/// deg/h. The Earth's constants (rate, ellipsoid, gravity) are in geo/earth.hpp.
#pragma once

#include <numbers>

namespace fogcal::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = kPi / 180.0;                 ///< one degree in rad
inline constexpr double kHour = 3600.0;                     ///< one hour in s
inline constexpr double kDph = kDeg / kHour;                ///< one deg/h in rad/s
inline constexpr double kArcsec = kDeg / 3600.0;            ///< one arcsecond in rad
inline constexpr double kNauticalMile = 1852.0;             ///< m
inline constexpr double kStandardGravity = 9.80665;         ///< g0 (CGPM 1901), m/s^2
inline constexpr double kMicroG = 1e-6 * kStandardGravity;  ///< one micro-g in m/s^2

constexpr double deg_to_rad(double deg) {
  return deg * kDeg;
}
constexpr double rad_to_deg(double rad) {
  return rad / kDeg;
}
constexpr double dph_to_rads(double dph) {
  return dph * kDph;
}
constexpr double rads_to_dph(double rads) {
  return rads / kDph;
}

}  // namespace fogcal::units
