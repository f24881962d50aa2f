// Alignment: coarse double vector, zero-velocity fine alignment, moored inertial-frame
// alignment, reference attitude, the latitude from the sensors; bad options and inputs.
#include "fogcal/nav/alignment.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/nav/navigate.hpp"
#include "fogcal/sim/attitudes.hpp"
#include "fogcal/sim/imu_simulator.hpp"
#include "fogcal/sim/trajectory.hpp"

namespace fogcal::nav {
namespace {

using units::kDeg;

double yaw_diff(double a, double b) {
  double d = a - b;
  return d - 360.0 * std::round(d / 360.0);
}

// Small-angle attitude error (deg) between two attitudes: tilt (E, N) and heading.
Eigen::Vector3d attitude_error_deg(const Attitude& est, const Attitude& truth) {
  const Eigen::Matrix3d m = dcm_from_attitude(est) * dcm_from_attitude(truth).transpose();
  const Eigen::AngleAxisd aa(m);
  return aa.angle() * aa.axis() / kDeg;
}

TrajectorySpec static_spec(double duration_s, double rate_hz = 100.0) {
  TrajectorySpec s = trajectory_preset("static24h");
  s.segments[0].duration_s = duration_s;
  s.rate_hz = rate_hz;
  return s;
}

TEST(Alignment, CoarseOnPerfectDataIsExact) {
  const TrajectorySpec spec = static_spec(60.0);
  const ImuLog log = simulate_ideal_increments(spec);
  AlignmentOptions o;
  o.method = AlignmentMethod::static_coarse;
  o.align_s = 60.0;
  const Geodetic pos = spec.origin;
  const AlignmentResult r = align(log, pos, o);
  EXPECT_NEAR(r.attitude.roll_deg, spec.initial.roll_deg, 1e-8);
  EXPECT_NEAR(r.attitude.pitch_deg, spec.initial.pitch_deg, 1e-8);
  EXPECT_NEAR(yaw_diff(r.attitude.yaw_deg, spec.initial.yaw_deg), 0.0, 1e-7);
  EXPECT_NEAR(r.lat_est_deg, spec.origin.lat_deg(),
              0.2);  // geodetic vs gravity direction: exact within deflection-free model
  EXPECT_EQ(r.samples, 6000u);
  EXPECT_NE(r.summary().find("coarse"), std::string::npos);
}

TEST(Alignment, LatitudeFromSensorsIsTheAngleToTheEarthAxis) {
  for (double lat : {-60.0, -10.0, 0.0, 34.246, 45.7, 80.0}) {
    const Eigen::Matrix3d c_bn = dcm_from_attitude(Attitude{3.0, -2.0, 120.0});
    const Eigen::Vector3d f_b = c_bn.transpose() * Eigen::Vector3d(0, 0, 9.8);
    const Eigen::Vector3d w_b = c_bn.transpose() * earth_rate_enu(lat * kDeg);
    EXPECT_NEAR(latitude_from_sensors(f_b, w_b) / kDeg, lat, 1e-9);
  }
}

TEST(Alignment, FineStaticAlignmentMeetsTheErrorBudget) {
  // Noisy triad with its true coefficients: tilt ~ accel bias / g, heading ~ east gyro bias /
  // (w_ie cos L).
  const TrajectorySpec spec = static_spec(600.0);
  ImuSimOptions so;
  so.seed = 7;
  const ImuSimResult sim = simulate_imu(spec, so);
  const ImuLog log = compensate_log(sim.imu, &so.now);
  AlignmentOptions o;
  o.method = AlignmentMethod::static_fine;
  o.align_s = 600.0;
  const Geodetic pos = spec.origin;
  const AlignmentResult r = align(log, pos, o);
  const Eigen::Vector3d e = attitude_error_deg(r.attitude, sim.truth.back().attitude);
  const double tilt_budget = 3.0 * 50e-6 / kDeg * 1e0 + 0.005;  // few x accel bias/g
  EXPECT_LT(std::abs(e.x()), tilt_budget);
  EXPECT_LT(std::abs(e.y()), tilt_budget);
  // Heading: bias instability 0.005 deg/h over w_ie cos L plus noise: well under 0.2 deg.
  EXPECT_LT(std::abs(e.z()), 0.2);
  EXPECT_NEAR(r.lat_est_deg, spec.origin.lat_deg(), 0.5);
}

TEST(Alignment, MooredInertialFrameAlignmentUnderSway) {
  TrajectorySpec spec = trajectory_preset("lake");
  spec.segments.resize(1);  // the moored, swaying start (600 s)
  for (bool noisy : {false, true}) {
    ImuSimOptions so =
        noisy ? ImuSimOptions{} : ImuSimOptions::noise_free(Coefficients::paper_preset());
    so.seed = 11;
    const ImuSimResult sim = simulate_imu(spec, so);
    const ImuLog log = compensate_log(sim.imu, &so.now);
    AlignmentOptions o;
    o.method = AlignmentMethod::moored;
    o.align_s = 300.0;
    o.coarse_fraction = 0.5;
    const Geodetic pos = spec.origin;
    const AlignmentResult r = align(log, pos, o);
    // Truth at the end of the window (truth is kept every 1 s from t = 0).
    const Attitude truth = sim.truth.points().at(300).attitude;
    ASSERT_NEAR(sim.truth.points().at(300).t_s, 300.0, 1e-9);
    const Eigen::Vector3d e = attitude_error_deg(r.attitude, truth);
    EXPECT_LT(e.head<2>().norm(), noisy ? 0.02 : 0.002) << e.transpose();
    EXPECT_LT(std::abs(e.z()), noisy ? 0.3 : 0.02) << e.transpose();
    // Without the fine stage, the inertial-frame coarse alignment alone is still close.
    o.coarse_fraction = 1.0;
    const AlignmentResult c = align(log, pos, o);
    const Eigen::Vector3d ec = attitude_error_deg(c.attitude, truth);
    EXPECT_LT(ec.head<2>().norm(), 0.05) << ec.transpose();
    EXPECT_LT(std::abs(ec.z()), 1.0) << ec.transpose();
  }
}

TEST(Alignment, ReferenceAttitudeIsTakenAsGiven) {
  const ImuLog log = simulate_ideal_increments(static_spec(10.0));
  AlignmentOptions o;
  o.method = AlignmentMethod::reference;
  const Attitude a{1.0, 2.0, -30.0};
  const AlignmentResult r = align(log, Geodetic{0.7, 2.0, 0.0}, o, a);
  EXPECT_NEAR(r.attitude.roll_deg, 1.0, 1e-9);
  EXPECT_NEAR(r.attitude.pitch_deg, 2.0, 1e-9);
  EXPECT_NEAR(r.attitude.yaw_deg, -30.0, 1e-9);
  EXPECT_EQ(r.samples, 0u);
  EXPECT_THROW(align(log, Geodetic{0.7, 2.0, 0.0}, o), OptionError);
}

TEST(Alignment, BadOptionsAndShortLogsAreRejected) {
  const ImuLog log = simulate_ideal_increments(static_spec(10.0));
  AlignmentOptions o;
  o.align_s = -1.0;
  EXPECT_THROW(o.validate(), OptionError);
  o.align_s = 60.0;  // longer than the log
  EXPECT_THROW(align(log, Geodetic{0.7, 2.0, 0.0}, o), InputError);
  EXPECT_THROW(alignment_method_from_string("gyrocompass"), OptionError);
  EXPECT_EQ(alignment_method_from_string("moored"), AlignmentMethod::moored);
}

}  // namespace
}  // namespace fogcal::nav
