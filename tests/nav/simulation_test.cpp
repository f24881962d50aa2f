// Trajectory and IMU simulation, and simulate-then-navigate: perfect increments reproduce the
// truth; the true coefficients navigate at the noise level; wrong coefficients grow the error
// as the linear error model predicts.
#include "fogcal/sim/imu_simulator.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_env.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/nav/navigate.hpp"
#include "fogcal/sim/attitudes.hpp"
#include "fogcal/sim/trajectory.hpp"
#include "nav_test_util.hpp"

namespace fogcal::nav {
namespace {

using units::kDeg;

TEST(Trajectory, PresetsAreValidAndLakeLooksLikeAShipRun) {
  for (const auto& name : trajectory_preset_names())
    EXPECT_NO_THROW(trajectory_preset(name).validate());
  const TrajectorySpec lake = trajectory_preset("lake");
  EXPECT_GT(lake.duration_s(), 3600.0);
  EXPECT_LT(lake.duration_s(), 7200.0);
  EXPECT_EQ(lake.segments.front().kind, SegmentKind::sway);
  EXPECT_EQ(trajectory_preset("static24h").samples(), 8640000u);
  EXPECT_THROW(trajectory_preset("moon"), OptionError);
}

TEST(Trajectory, JsonSegmentsAreParsedAndChecked) {
  const auto j = nlohmann::json::parse(R"({"lat_deg": 30, "lon_deg": 120, "rate_hz": 50,
    "segments": [{"type": "static", "duration_s": 10},
                 {"type": "accelerate", "duration_s": 20, "accel_mps2": 0.5},
                 {"type": "turn", "duration_s": 9, "turn_rate_dps": 10,
                  "oscillation": {"roll_amp_deg": 2, "roll_period_s": 5, "ramp_s": 2}}]})");
  const TrajectorySpec t = trajectory_from_json(j, "test.json");
  EXPECT_EQ(t.segments.size(), 3u);
  EXPECT_EQ(t.samples(), 39u * 50u);
  auto bad = j;
  bad["segments"][0]["duraton_s"] = 3;
  EXPECT_THROW(trajectory_from_json(bad, "test.json"), InputError);
  bad = j;
  bad["segments"][0]["duration_s"] = 10.005;  // not a whole number of samples
  EXPECT_THROW(trajectory_from_json(bad, "test.json"), InputError);
  bad = j;
  bad["segments"][1]["accel_mps2"] = -0.5;  // negative speed
  EXPECT_THROW(trajectory_from_json(bad, "test.json"), InputError);
  bad = j;
  bad["segments"].push_back({{"type", "static"}, {"duration_s", 1}});  // moving: static refused
  EXPECT_THROW(trajectory_from_json(bad, "test.json"), InputError);
}

TEST(Simulation, PerfectIncrementsReproduceTheTruth) {
  // The whole lake run (turns, accelerations, sway) from the true initial state; under the
  // sanitizers its first 38 min (mooring, 6 m/s, a turn).
  TrajectorySpec spec = trajectory_preset("lake");
  if (test::sanitized()) spec.segments.resize(6);
  TrajectoryLog truth;
  const ImuLog log = simulate_ideal_increments(spec, &truth, 1.0);
  NavigateOptions o;
  o.alignment.method = AlignmentMethod::reference;
  const NavigateResult r = navigate(log, o, &truth);
  EXPECT_EQ(r.samples, spec.samples());
  EXPECT_LT(r.errors.max_m, 0.3) << r.summary();
  // Attitude and velocity at the end.
  const TrajectoryPoint& last = r.trajectory.back();
  EXPECT_NEAR(last.t_s, truth.back().t_s, 1e-6);
  EXPECT_LT((last.vel_enu_mps - truth.back().vel_enu_mps).norm(), 1e-3);
  const Eigen::Matrix3d m =
      dcm_from_attitude(last.attitude) * dcm_from_attitude(truth.back().attitude).transpose();
  EXPECT_LT(Eigen::AngleAxisd(m).angle(), 1e-6);
}

TEST(Simulation, SameSeedSameLogOtherSeedOtherLog) {
  FOGCAL_RELEASE_ONLY("determinism over three 11-min simulations");
  TrajectorySpec spec = trajectory_preset("lake");
  spec.segments.resize(2);
  ImuSimOptions o;
  o.seed = 5;
  const ImuSimResult a = simulate_imu(spec, o);
  const ImuSimResult b = simulate_imu(spec, o);
  o.seed = 6;
  const ImuSimResult c = simulate_imu(spec, o);
  EXPECT_TRUE(a.imu.gyro == b.imu.gyro);
  EXPECT_TRUE(a.imu.accel == b.imu.accel);
  EXPECT_FALSE(a.imu.gyro == c.imu.gyro);
  EXPECT_EQ(a.gnss.size(), 661u);  // 1 Hz over 660 s, including t = 0
  EXPECT_EQ(a.truth.size(), 661u);
}

TEST(Simulation, RawOutputsFollowTheFogModel) {
  const TrajectorySpec spec = trajectory_preset("static24h");
  TrajectorySpec s = spec;
  s.segments[0].duration_s = 1.0;
  const Coefficients now = Coefficients::paper_preset();
  const ImuSimResult sim = simulate_imu(s, ImuSimOptions::noise_free(now));
  const Eigen::Vector3d w_dph =
      dcm_from_attitude(s.initial).transpose() * earth_rate_enu(s.origin.lat_rad) / units::kDph;
  const Eigen::Vector3d n = fog_output(now, w_dph);
  EXPECT_LT((sim.imu.gyro.col(0) - n).norm(), 1e-9 * n.norm());
  // Compensating with the same set gives back the Earth rate.
  const ImuLog log = compensate_log(sim.imu, &now);
  EXPECT_LT((log.dtheta_rad.col(5) / 0.01 / units::kDph - w_dph).norm(), 1e-9);
  // Raw outputs need coefficients.
  EXPECT_THROW(compensate_log(sim.imu, nullptr), OptionError);
}

// Attitude error phi of an estimate, C~ = (I - [phi x]) C.
Eigen::Vector3d phi_of(const Attitude& est, const Attitude& truth) {
  const Eigen::Matrix3d m =
      Eigen::Matrix3d::Identity() - dcm_from_attitude(est) * dcm_from_attitude(truth).transpose();
  return Eigen::Vector3d(m(2, 1), m(0, 2), m(1, 0));
}

TEST(SimulateThenNavigate, StaticTrueVersusWrongCoefficients) {
  // The triad drifted: "now" differs from the stale preset by a few 0.001 deg/h, tens of ppm
  // and ~1e-5 rad (navigation.md). Noise off so that the prediction is deterministic.
  TrajectorySpec spec = trajectory_preset("static24h");
  spec.rate_hz = 10.0;
  const double hours = test::sanitized() ? 2.0 : 24.0;
  spec.segments[0].duration_s = hours * 3600.0;
  const Coefficients stale = Coefficients::paper_preset();
  Coefficients now = stale;
  now[Kgx] *= 1.0 + 30e-6;
  now[Kgz] *= 1.0 - 20e-6;
  now[wxo] += 0.004;
  now[wyo] -= 0.003;
  now[wzo] += 0.006;
  now[Egxy] += 1e-5;
  now[Egzx] -= 1e-5;
  ImuSimOptions so = ImuSimOptions::noise_free(now);
  const ImuSimResult sim = simulate_imu(spec, so);
  NavigateOptions o;
  o.alignment.align_s = 300.0;
  const std::vector<NavigateResult> rs = navigate_each(sim.imu, {now, stale}, o, &sim.truth);
  const NavigateResult& good = rs[0];
  const NavigateResult& bad = rs[1];
  EXPECT_LT(good.errors.max_m, 5.0) << good.summary();
  // Wrong coefficients: the linear error model from the compensated-rate error and the
  // alignment's attitude error.
  const Eigen::Matrix3d c_bn = dcm_from_attitude(spec.initial);
  const Eigen::Vector3d w_dph =
      c_bn.transpose() * earth_rate_enu(spec.origin.lat_rad) / units::kDph;
  const Eigen::Vector3d eps_b = (compensate(stale, fog_output(now, w_dph)) - w_dph) * units::kDph;
  const Eigen::Vector3d phi0 = phi_of(bad.alignment.attitude, spec.initial);
  const Eigen::Vector2d pred =
      test::linear_static_error(spec.origin.lat_rad, spec.origin.h_m, c_bn * eps_b,
                                Eigen::Vector3d::Zero(), phi0, bad.duration_s);
  const double mag = pred.norm();
  EXPECT_GT(mag, 10.0 * good.errors.max_m + 100.0);
  EXPECT_NEAR(bad.errors.final_north_m, pred.x(), 0.03 * mag + 5.0) << bad.summary();
  EXPECT_NEAR(bad.errors.final_east_m, pred.y(), 0.03 * mag + 5.0) << bad.summary();
}

TEST(SimulateThenNavigate, LakeRunAtTheNoiseLevelWithTheTrueCoefficients) {
  FOGCAL_RELEASE_ONLY("a 38-min to 2-h lake run navigated six times");
  TrajectorySpec spec = trajectory_preset("lake");
  // Under the sanitizers: the first 38 min (mooring, 6 m/s, a turn).
  if (test::sanitized()) spec.segments.resize(6);
  Coefficients stale = Coefficients::paper_preset();
  stale[wxo] -= 0.02;
  stale[wyo] += 0.02;
  stale[wzo] += 0.01;
  stale[Kgz] *= 1.0 + 50e-6;
  NavigateOptions o;
  o.alignment.method = AlignmentMethod::moored;
  o.alignment.align_s = 300.0;
  o.alignment.coarse_fraction = 0.5;
  // Noise-free: the true coefficients navigate exactly; the stale ones show their own error.
  ImuSimOptions clean = ImuSimOptions::noise_free(Coefficients::paper_preset());
  clean.accel = AccelErrorOptions::none();
  const ImuSimResult sim0 = simulate_imu(spec, clean);
  const auto r0 = navigate_each(sim0.imu, {clean.now, stale}, o, &sim0.truth);
  EXPECT_NEAR(r0[0].duration_s, spec.duration_s() - 300.0, 1e-6);
  EXPECT_LT(r0[0].errors.max_m, 1.0) << r0[0].summary();
  EXPECT_GT(r0[1].errors.max_m, test::sanitized() ? 200.0 : 1000.0) << r0[1].summary();
  // Paper Table 4 gyro noise (no accelerometer errors, DGPS reference).
  ImuSimOptions so;
  so.seed = 3;
  so.accel = AccelErrorOptions::none();
  const ImuSimResult sim = simulate_imu(spec, so);
  const auto rs = navigate_each(sim.imu, {so.now, stale}, o, &sim.gnss);
  // Noise level: the alignment's heading error is the east bias of the moment (bias
  // instability 0.005 deg/h / (w_ie cos L) ~ 0.02 deg), and the flicker bias wanders on after
  // the alignment by ~B: R psi w_ie cos L t and R dB t are each ~1 km after 1.2 h (measured
  // 2.25 km for this seed; the single Gauss-Markov bias of fogcal 0.1 gave ~1 km).
  EXPECT_LT(rs[0].errors.final_m, 3500.0) << rs[0].summary();
  // Errors superpose: the stale set adds what it added without noise.
  const double dn = rs[1].errors.final_north_m - rs[0].errors.final_north_m;
  const double de = rs[1].errors.final_east_m - rs[0].errors.final_east_m;
  const double mag = std::hypot(r0[1].errors.final_north_m, r0[1].errors.final_east_m);
  EXPECT_NEAR(dn, r0[1].errors.final_north_m, 0.1 * mag + 50.0);
  EXPECT_NEAR(de, r0[1].errors.final_east_m, 0.1 * mag + 50.0);
  // Accelerometer biases (tens of ug) are absorbed into the tilt at alignment but not after
  // the heading changes: Schuler errors up to ~2 R bias/g.
  so.accel = AccelErrorOptions{};
  const ImuSimResult sim_a = simulate_imu(spec, so);
  const NavigateResult ra = navigate(sim_a.imu, &so.now, o, &sim_a.gnss);
  EXPECT_LT(ra.errors.max_m, 1500.0 + 2.0 * wgs84::kA * 50e-6) << ra.summary();
}

}  // namespace
}  // namespace fogcal::nav

namespace fogcal::nav {
namespace {

TEST(Navigate, BadInputsAndOptionsAreRejected) {
  TrajectorySpec spec = trajectory_preset("static24h");
  spec.segments[0].duration_s = 60.0;
  ImuLog log = simulate_ideal_increments(spec);
  NavigateOptions o;
  o.alignment.align_s = 30.0;
  EXPECT_NO_THROW(navigate(log, o));
  log.pos0.reset();  // no position anywhere
  EXPECT_THROW(navigate(log, o), OptionError);
  o.initial_position = Geodetic::from_degrees(45.7, 126.6, 150.0);
  EXPECT_NO_THROW(navigate(log, o));
  o.output_interval_s = 0.0;
  EXPECT_THROW(navigate(log, o), OptionError);
  o.output_interval_s = 1.0;
  o.alignment.align_s = 120.0;  // longer than the log
  EXPECT_THROW(navigate(log, o), InputError);
  o.alignment.align_s = 30.0;
  log.dv_mps.resize(3, 0);  // no accelerometer
  EXPECT_THROW(navigate(log, o), InputError);
}

}  // namespace
}  // namespace fogcal::nav
