// The WGS-84 Earth model against published values (NIMA TR8350.2): normal gravity at the
// equator and the pole, the free-air gradient, the radii of curvature, the Earth rate.
#include "fogcal/geo/earth.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "fogcal/sim/attitudes.hpp"

namespace fogcal {
namespace {

TEST(Earth, NormalGravityMatchesTheWgs84Table) {
  EXPECT_NEAR(normal_gravity(0.0, 0.0), 9.7803253359, 1e-10);
  EXPECT_NEAR(normal_gravity(M_PI / 2.0, 0.0), 9.8321849378, 1e-9);
  EXPECT_NEAR(normal_gravity(-M_PI / 2.0, 0.0), 9.8321849378, 1e-9);
  // Free-air gradient about 0.3086 mGal/m: 1 km up loses ~3.086e-3 m/s^2.
  const double lat = 45.0 * units::kDeg;
  EXPECT_NEAR(normal_gravity(lat, 0.0) - normal_gravity(lat, 1000.0), 3.086e-3, 0.006e-3);
}

TEST(Earth, RadiiOfCurvature) {
  const EarthPoint eq = earth_point(Geodetic{0.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
  EXPECT_NEAR(eq.rm_h, wgs84::kA * (1.0 - wgs84::kE2), 1e-6);  // 6 335 439.327 m
  EXPECT_NEAR(eq.rm_h, 6335439.327, 1e-3);
  EXPECT_NEAR(eq.rn_h, wgs84::kA, 1e-9);
  const EarthPoint pole = earth_point(Geodetic{M_PI / 2.0 - 1e-9, 0.0, 0.0}, {0, 0, 0});
  EXPECT_NEAR(pole.rn_h, 6399593.6258, 1e-3);  // polar radius of curvature c
  EXPECT_NEAR(pole.rm_h, 6399593.6258, 1e-3);
  // offset_enu: 1 km north at 45 deg is 1000 / R_M rad of latitude.
  const Geodetic p = Geodetic::from_degrees(45.0, 10.0, 0.0);
  const EarthPoint e = earth_point(p, Eigen::Vector3d::Zero());
  const Geodetic q = offset_enu(p, 0.0, 1000.0, 5.0);
  EXPECT_NEAR(q.lat_rad - p.lat_rad, 1000.0 / e.rm_h, 1e-15);
  EXPECT_DOUBLE_EQ(q.lon_rad, p.lon_rad);
  EXPECT_DOUBLE_EQ(q.h_m, 5.0);
}

TEST(Earth, EarthRateIsTheSiderealRate) {
  // One sidereal day is 86164.0905 s.
  EXPECT_NEAR(wgs84::kEarthRate, 2.0 * M_PI / 86164.0905, 1e-10);
  EXPECT_NEAR(wgs84::kEarthRateDph, 15.041067, 1e-6);
}

TEST(Earth, EarthRateInBody) {
  const double lat = 45.7;
  for (const auto& a : cube_attitudes_24()) {
    EXPECT_NEAR(earth_rate_body_dph(a, lat * units::kDeg).norm(), wgs84::kEarthRateDph, 1e-12);
  }
  const Eigen::Vector3d level = earth_rate_body_dph({0, 0, 0}, lat * units::kDeg);
  EXPECT_NEAR(level.x(), 0.0, 1e-12);
  EXPECT_NEAR(level.y(), wgs84::kEarthRateDph * std::cos(lat * units::kDeg), 1e-12);
  EXPECT_NEAR(level.z(), wgs84::kEarthRateDph * std::sin(lat * units::kDeg), 1e-12);
}

}  // namespace
}  // namespace fogcal
