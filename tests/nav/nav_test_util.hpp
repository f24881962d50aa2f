// Shared helpers of the navigation tests: sanitizer-aware durations and the static linear
// error model (ENU, psi-angle convention C~ = (I - [phi x]) C, fixed height), navigation.md.
#pragma once

#include <cstdlib>
#include <cstring>

#include <Eigen/Core>

#include "../test_env.hpp"
#include "fogcal/geo/earth.hpp"

namespace fogcal::nav::test {

/// True under FOGCAL_SANITIZED=1 (ASan/UBSan runs are 5-10x slower: shorten long runs).
using fogcal::testing::sanitized;

/// Linear static error model: phi (3), dvE, dvN, dlat, dlon (rad). Returns the North and East
/// errors a*dlat, a*dlon*cos L after t_s with a constant gyro error eps_n (rad/s, ENU) and
/// accelerometer error nabla_n (m/s^2, ENU), from the initial attitude error phi0.
inline Eigen::Vector2d linear_static_error(double lat_rad, double h_m, const Eigen::Vector3d& eps_n,
                                           const Eigen::Vector3d& nabla_n,
                                           const Eigen::Vector3d& phi0, double t_s) {
  using V = Eigen::Matrix<double, 7, 1>;
  const EarthPoint e = earth_point(Geodetic{lat_rad, 0.0, h_m}, Eigen::Vector3d::Zero());
  const double wie = wgs84::kEarthRate;
  const Eigen::Vector3d f_n(0.0, 0.0, e.g_mps2);
  const double tl = e.sin_lat / e.cos_lat;
  auto deriv = [&](const V& x) {
    const Eigen::Vector3d phi = x.head<3>();
    const double dve = x[3], dvn = x[4], dlat = x[5];
    const Eigen::Vector3d dw_in(-dvn / e.rm_h, -wie * e.sin_lat * dlat + dve / e.rn_h,
                                wie * e.cos_lat * dlat + dve * tl / e.rn_h);
    const Eigen::Vector3d phi_dot = -e.w_ie_n.cross(phi) + dw_in - eps_n;
    const Eigen::Vector3d dv(dve, dvn, 0.0);
    const Eigen::Vector3d dv_dot = f_n.cross(phi) - 2.0 * e.w_ie_n.cross(dv) + nabla_n;
    V d;
    d << phi_dot, dv_dot.x(), dv_dot.y(), dvn / e.rm_h, dve / (e.rn_h * e.cos_lat);
    return d;
  };
  V x = V::Zero();
  x.head<3>() = phi0;
  const double h = 1.0;
  const int n = static_cast<int>(t_s / h);
  for (int i = 0; i < n; ++i) {
    const V k1 = deriv(x), k2 = deriv(x + 0.5 * h * k1), k3 = deriv(x + 0.5 * h * k2),
            k4 = deriv(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return {wgs84::kA * x[5], wgs84::kA * x[6] * e.cos_lat};
}

}  // namespace fogcal::nav::test
