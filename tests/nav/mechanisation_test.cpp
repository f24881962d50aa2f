// Mechanisation: perfect static IMU, analytic coning, a single gyro bias vs the linear error
// model, sculling/rotation sanity.
#include "fogcal/nav/mechanisation.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/nav/metrics.hpp"
#include "fogcal/sim/attitudes.hpp"
#include "fogcal/sim/trajectory.hpp"
#include "nav_test_util.hpp"

namespace fogcal::nav {
namespace {

using units::kDeg;

TEST(Earth, GravityAndRadiiMatchWgs84) {
  // Normal gravity at the equator and the pole (Somigliana).
  EXPECT_NEAR(normal_gravity(0.0, 0.0), 9.7803253359, 1e-9);
  EXPECT_NEAR(normal_gravity(90.0 * kDeg, 0.0), 9.8321849378, 1e-7);
  // Free-air gradient ~ -3.086e-6 /s^2.
  EXPECT_NEAR((normal_gravity(45 * kDeg, 1000.0) - normal_gravity(45 * kDeg, 0.0)) / 1000.0,
              -3.086e-6, 0.01e-6);
  const EarthPoint e = earth_point(Geodetic{0.0, 0.0, 0.0}, Eigen::Vector3d::Zero());
  EXPECT_NEAR(e.rn_h, wgs84::kA, 1e-6);
  EXPECT_NEAR(e.rm_h, wgs84::kA * (1 - wgs84::kE2), 1e-6);
  const EarthPoint m = earth_point(Geodetic{0.5, 0.0, 0.0}, Eigen::Vector3d(10, 5, 0));
  EXPECT_NEAR(m.w_en_n.x(), -5.0 / m.rm_h, 1e-18);
  EXPECT_NEAR(m.w_en_n.z(), 10.0 * std::tan(0.5) / m.rn_h, 1e-18);
}

// Runs the static trajectory generator into the mechanisation (no storage).
struct StaticRun {
  double north_m = 0, east_m = 0, vel_mps = 0;
};
StaticRun run_static(const TrajectorySpec& spec, const Eigen::Vector3d& gyro_bias_rads,
                     const std::optional<Eigen::Quaterniond>& q0 = std::nullopt) {
  TrajectoryGenerator gen(spec);
  NavState s;
  s.q_bn = q0 ? *q0 : Eigen::Quaterniond(dcm_from_attitude(spec.initial));
  s.pos = spec.origin;
  Mechanisation mech(s);
  Eigen::Vector3d dth, dv;
  while (!gen.done()) {
    gen.next(dth, dv);
    mech.update(dth + gyro_bias_rads * gen.dt_s(), dv, gen.dt_s());
  }
  const NavState& f = mech.state();
  StaticRun r;
  r.north_m = wgs84::kA * (f.pos.lat_rad - s.pos.lat_rad);
  r.east_m = wgs84::kA * (f.pos.lon_rad - s.pos.lon_rad) * std::cos(s.pos.lat_rad);
  r.vel_mps = f.vel_enu_mps.norm();
  return r;
}

TEST(Mechanisation, PerfectStationaryImuDoesNotDrift) {
  TrajectorySpec spec = trajectory_preset("static24h");  // 24 h at 100 Hz
  if (test::sanitized()) spec.segments[0].duration_s = 2 * 3600.0;
  const StaticRun r = run_static(spec, Eigen::Vector3d::Zero());
  EXPECT_LT(std::hypot(r.north_m, r.east_m), 0.05) << r.north_m << " " << r.east_m;
  EXPECT_LT(r.vel_mps, 1e-6);
}

TEST(Mechanisation, SingleGyroBiasFollowsTheLinearErrorModel) {
  TrajectorySpec spec = trajectory_preset("static24h");
  spec.rate_hz = 10.0;  // the error model does not depend on the rate; keeps the test fast
  const double hours = test::sanitized() ? 2.0 : 24.0;
  spec.segments[0].duration_s = hours * 3600.0;
  const Eigen::Vector3d eps_b(0.004 * units::kDph, -0.003 * units::kDph, 0.01 * units::kDph);
  const StaticRun r = run_static(spec, eps_b);
  const Eigen::Matrix3d c_bn = dcm_from_attitude(spec.initial);
  const Eigen::Vector2d pred = test::linear_static_error(
      spec.origin.lat_rad, spec.origin.h_m, c_bn * eps_b, Eigen::Vector3d::Zero(),
      Eigen::Vector3d::Zero(), spec.duration_s());
  const double mag = pred.norm();
  ASSERT_GT(mag, 100.0);
  EXPECT_NEAR(r.north_m, pred.x(), 0.02 * mag + 1.0);
  EXPECT_NEAR(r.east_m, pred.y(), 0.02 * mag + 1.0);
}

TEST(Mechanisation, PolarAxisBiasGivesTheTwentyFourHourRule) {
  if (test::sanitized()) GTEST_SKIP() << "24 h run skipped under the sanitizers";
  // A bias about the Earth axis makes the computed frame drift in longitude at eps_polar:
  // East error R cos L eps_polar t = 1443 cos L nmi per deg/h per 24 h, ~1018 at 45 deg
  // (navigation.md). An up-axis bias has the polar component eps sin L: ~720 nmi per deg/h,
  // so 0.005 deg/h gives ~3.6 nmi.
  TrajectorySpec spec = trajectory_preset("static24h");
  spec.rate_hz = 10.0;
  spec.origin = Geodetic::from_degrees(45.0, spec.origin.lon_deg(), spec.origin.h_m);
  spec.initial = Attitude{0.0, 0.0, 0.0};
  const double eps_dph = 0.01;
  const Eigen::Vector3d eps_n = earth_rate_enu(45 * kDeg).normalized() * eps_dph * units::kDph;
  const StaticRun r = run_static(spec, eps_n);  // body = ENU at this attitude
  const double err_nmi = std::hypot(r.north_m, r.east_m) / units::kNauticalMile;
  EXPECT_NEAR(err_nmi, 1018.0 * eps_dph, 0.03 * 1018.0 * eps_dph);
  const StaticRun u = run_static(spec, Eigen::Vector3d(0, 0, eps_dph * units::kDph));
  const double up_nmi = std::hypot(u.north_m, u.east_m) / units::kNauticalMile;
  EXPECT_NEAR(up_nmi, 1018.0 * std::sin(45 * kDeg) * eps_dph, 0.05 * 720.0 * eps_dph);
}

// Classic coning: body attitude q(t) = (cos a/2, 0, sin a/2 cos Wt, sin a/2 sin Wt).
Eigen::Quaterniond cone_q(double a, double w, double t) {
  return Eigen::Quaterniond(std::cos(a / 2), 0.0, std::sin(a / 2) * std::cos(w * t),
                            std::sin(a / 2) * std::sin(w * t));
}
Eigen::Vector3d cone_increment(double a, double w, double t0, double t1) {
  return Eigen::Vector3d(-2.0 * w * std::pow(std::sin(a / 2), 2) * (t1 - t0),
                         std::sin(a) * (std::cos(w * t1) - std::cos(w * t0)),
                         std::sin(a) * (std::sin(w * t1) - std::sin(w * t0)));
}

// Drift rate (rad/s, about the cone axis) of the body attitude algorithm.
double coning_drift(double a, double w, double h, double duration, bool coning) {
  Eigen::Quaterniond q = cone_q(a, w, 0.0);
  Eigen::Vector3d prev = cone_increment(a, w, -h, 0.0);
  const int n = static_cast<int>(duration / h);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d d = cone_increment(a, w, k * h, (k + 1) * h);
    Mechanisation::update_body_attitude(q, prev, d, coning);
    prev = d;
  }
  const Eigen::Quaterniond err = cone_q(a, w, n * h).conjugate() * q;
  const Eigen::AngleAxisd aa(err);
  return (aa.angle() * aa.axis()).x() / (n * h);
}

TEST(Mechanisation, ConingDriftMatchesTheory) {
  const double a = 1.0 * kDeg;
  const double w = 2.0 * units::kPi * 10.0;  // 10 Hz cone
  const double h = 0.002;                    // 500 Hz
  const double d1 = coning_drift(a, w, h, 20.0, true);
  const double d2 = coning_drift(a, w, h / 2, 20.0, true);
  // Two-sample algorithm: residual ~ a^2 W^5 h^4 / 60, fourth order in h.
  const double theory = a * a * std::pow(w, 5) * std::pow(h, 4) / 60.0;
  EXPECT_NEAR(std::abs(d1), theory, 0.1 * theory) << d1;
  EXPECT_NEAR(d1 / d2, 16.0, 1.0);
  // Without the coning term the drift is second order and far larger.
  const double d0 = coning_drift(a, w, h, 20.0, false);
  EXPECT_GT(std::abs(d0), 50.0 * std::abs(d1));
}

TEST(Mechanisation, RotationVectorQuaternionIsExactForLargeAndSmallAngles) {
  for (double ang : {1e-9, 1e-4, 1e-3, 0.5, 2.0}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
    const Eigen::Quaterniond q = quaternion_from_rotation_vector(axis * ang);
    const Eigen::Quaterniond ref(Eigen::AngleAxisd(ang, axis));
    EXPECT_NEAR(q.angularDistance(ref), 0.0, 1e-15) << ang;
  }
}

TEST(Mechanisation, OptionsAreValidated) {
  MechanisationOptions o;
  o.vertical_tau_s = 0.0;
  EXPECT_THROW(o.validate(), OptionError);
}

TEST(Metrics, PositioningErrorIsPaperEquation15) {
  const double lat = 45.0;
  const double d = 1.0 / 60.0;  // one arc minute of latitude ~ 1 nmi
  const Geodetic ref = Geodetic::from_degrees(lat, 10.0);
  EXPECT_NEAR(positioning_error_m(ref, Geodetic::from_degrees(lat + d, 10.0)), wgs84::kA * d * kDeg,
              1e-6);
  EXPECT_NEAR(positioning_error_m(ref, Geodetic::from_degrees(lat, 10.0 + d)),
              wgs84::kA * d * kDeg * std::cos(lat * kDeg), 1e-6);
}

}  // namespace
}  // namespace fogcal::nav
