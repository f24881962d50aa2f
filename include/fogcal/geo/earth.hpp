/// @file
/// The WGS-84 Earth model, defined once for the whole library: the simulators, the
/// mechanisation, the alignment and the calibration share it, so that perfect increments
/// reproduce the truth and every "Earth rate" or "gravity" in fogcal is the same number.
///
/// Frames: navigation frame ENU (East-North-Up); position geodetic (geo/geodetic.hpp).
///   R_M = a (1 - e^2) / (1 - e^2 sin^2 L)^1.5          meridian radius of curvature
///   R_N = a / sqrt(1 - e^2 sin^2 L)                    prime-vertical radius of curvature
///   w_ie^n = w_ie (0, cos L, sin L)                     Earth rate in ENU
///   w_en^n = (-v_N/(R_M+h), v_E/(R_N+h), v_E tan L/(R_N+h))   transport rate in ENU
///   g = g_e (1 + k sin^2 L) / sqrt(1 - e^2 sin^2 L) * (1 - 2h/a (1 + f + m - 2 f sin^2 L)
///       + 3 h^2 / a^2)                                 Somigliana normal gravity with height
/// Gravity vector in ENU: (0, 0, -g). Constants from navigation.md (WGS-84).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

#include "fogcal/geo/attitude.hpp"
#include "fogcal/geo/geodetic.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal {

namespace wgs84 {
inline constexpr double kA = 6378137.0;                            ///< semi-major axis, m
inline constexpr double kF = 1.0 / 298.257223563;                  ///< flattening
inline constexpr double kE2 = 6.69437999014e-3;                    ///< first eccentricity squared
inline constexpr double kEarthRate = 7.292115e-5;                  ///< rad/s
inline constexpr double kEarthRateDph = kEarthRate / units::kDph;  ///< 15.041067... deg/h
inline constexpr double kGammaE = 9.7803253359;           ///< normal gravity at the equator, m/s^2
inline constexpr double kSomiglianaK = 0.00193185265241;  ///< Somigliana constant k
inline constexpr double kM = 0.00344978650684;            ///< w^2 a^2 b / GM
}  // namespace wgs84

/// Normal gravity (Somigliana with the second-order height term), m/s^2.
inline double normal_gravity(double lat_rad, double h_m) {
  const double s2 = std::sin(lat_rad) * std::sin(lat_rad);
  const double g0 =
      wgs84::kGammaE * (1.0 + wgs84::kSomiglianaK * s2) / std::sqrt(1.0 - wgs84::kE2 * s2);
  const double a = wgs84::kA;
  return g0 * (1.0 - 2.0 * h_m / a * (1.0 + wgs84::kF + wgs84::kM - 2.0 * wgs84::kF * s2) +
               3.0 * h_m * h_m / (a * a));
}
inline double normal_gravity(const Geodetic& p) {
  return normal_gravity(p.lat_rad, p.h_m);
}

/// Earth rate in ENU at latitude L, rad/s.
inline Eigen::Vector3d earth_rate_enu(double lat_rad) {
  return {0.0, wgs84::kEarthRate * std::cos(lat_rad), wgs84::kEarthRate * std::sin(lat_rad)};
}
/// The same in deg/h (the FOG model's unit).
inline Eigen::Vector3d earth_rate_enu_dph(double lat_rad) {
  return {0.0, wgs84::kEarthRateDph * std::cos(lat_rad), wgs84::kEarthRateDph * std::sin(lat_rad)};
}
/// Earth rate seen by a static body at attitude `a`: C_n^b w_ie^n, deg/h.
inline Eigen::Vector3d earth_rate_body_dph(const Attitude& a, double lat_rad) {
  return dcm_from_attitude(a).transpose() * earth_rate_enu_dph(lat_rad);
}

/// Everything the mechanisation needs at one position and velocity.
struct EarthPoint {
  double sin_lat = 0.0;
  double cos_lat = 1.0;
  double rm_h = wgs84::kA;                           ///< R_M + h, m
  double rn_h = wgs84::kA;                           ///< R_N + h, m
  double g_mps2 = 9.8;                               ///< normal gravity magnitude
  Eigen::Vector3d w_ie_n = Eigen::Vector3d::Zero();  ///< Earth rate, ENU, rad/s
  Eigen::Vector3d w_en_n = Eigen::Vector3d::Zero();  ///< transport rate, ENU, rad/s

  Eigen::Vector3d w_in_n() const { return w_ie_n + w_en_n; }
  /// Gravity plus Coriolis/centripetal acceleration for velocity v: g^n - (2 w_ie + w_en) x v.
  Eigen::Vector3d gravity_coriolis(const Eigen::Vector3d& vel_enu) const {
    return Eigen::Vector3d(0.0, 0.0, -g_mps2) - (2.0 * w_ie_n + w_en_n).cross(vel_enu);
  }
  /// Position rate (dlat/dt, dlon/dt, dh/dt) for velocity v (rad/s, rad/s, m/s).
  Eigen::Vector3d position_rate(const Eigen::Vector3d& vel_enu) const {
    return Eigen::Vector3d(vel_enu.y() / rm_h, vel_enu.x() / (rn_h * cos_lat), vel_enu.z());
  }
};

/// Earth quantities at position `pos` and ENU velocity `vel` (m/s).
inline EarthPoint earth_point(const Geodetic& pos, const Eigen::Vector3d& vel) {
  EarthPoint e;
  e.sin_lat = std::sin(pos.lat_rad);
  e.cos_lat = std::cos(pos.lat_rad);
  const double q = 1.0 - wgs84::kE2 * e.sin_lat * e.sin_lat;
  const double rn = wgs84::kA / std::sqrt(q);
  const double rm = rn * (1.0 - wgs84::kE2) / q;
  e.rm_h = rm + pos.h_m;
  e.rn_h = rn + pos.h_m;
  e.g_mps2 = normal_gravity(pos);
  e.w_ie_n = earth_rate_enu(pos.lat_rad);
  const double tan_lat = e.sin_lat / e.cos_lat;
  e.w_en_n = Eigen::Vector3d(-vel.y() / e.rm_h, vel.x() / e.rn_h, vel.x() * tan_lat / e.rn_h);
  return e;
}

/// Adds a local-level displacement (north, east metres; up metres) to a position, with the
/// radii of curvature at `pos`.
inline Geodetic offset_enu(const Geodetic& pos, double east_m, double north_m, double up_m) {
  const EarthPoint e = earth_point(pos, Eigen::Vector3d::Zero());
  return {pos.lat_rad + north_m / e.rm_h, pos.lon_rad + east_m / (e.rn_h * e.cos_lat),
          pos.h_m + up_m};
}

}  // namespace fogcal
