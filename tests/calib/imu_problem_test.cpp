#include "fogcal/calib/imu_problem.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include "imu_test_util.hpp"

#include "fogcal/calib/residual_noise.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/sim/rotation_simulator.hpp"

namespace fogcal::calib {
namespace {

constexpr double kGamma45 = 9.806197769373233;  // WGS-84 Somigliana at 45 deg, h = 0 (by hand)
const Geodetic kSite45 = Geodetic::from_degrees(45.0, 0.0, 0.0);

ImuDwell dwell(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double start) {
  ImuDwell d;
  d.label = "D";
  d.start_s = start;
  d.dwell_s = 100.0;
  d.gyro = gyro;
  d.accel = accel;
  return d;
}

ImuDwellData two_dwells() {
  ImuDwellData d;
  d.source = "hand";
  d.gyro_unit = GyroUnit::dph;
  d.dt_s = 0.01;
  d.dwells = {
      dwell({0.0, 0.0, 15.0}, {3.0, 0.0, 9.0}, 0.0),
      dwell({1.0, 2.0, 10.0}, {0.0, 0.0, kGamma45 * 1.0002 + 0.002 * 1.0002 + 1e-3}, 200.0)};
  return d;
}

TEST(ImuProblem, NormalGravityAt45Degrees) {
  EXPECT_NEAR(normal_gravity(kSite45), kGamma45, 1e-12);
}

TEST(ImuProblem, HandComputedAccelerometerAndVerticalResiduals) {
  const ImuDwellData d = two_dwells();
  AccelCoefficients a = AccelCoefficients::ideal();
  a[Kaz] = 1.0002;
  a[azo] = 0.002;
  a[Eazx] = 1e-4;  // f_z = g_z - Eazx f_x
  const Coefficients g = Coefficients::ideal(1.0);
  const ImuParameters z = imu_parameters(g, a);
  const ImuProblem p(d, kSite45, z);
  Eigen::VectorXd r;
  p.evaluate(SourceSet::norm_vertical(), z, r);
  ASSERT_EQ(r.size(), 6);
  // Dwell 1: g = (3, 0, (9/1.0002 - 0.002)), f_z = g_z - 1e-4 * 3.
  const double fz1 = 9.0 / 1.0002 - 0.002 - 3e-4;
  EXPECT_NEAR(r[0], std::sqrt(9.0 + fz1 * fz1) - kGamma45, 1e-13);
  // Dwell 2: everything on z: (gamma 1.0002 + 0.002 1.0002 + 1e-3) / 1.0002 - 0.002 - gamma.
  EXPECT_NEAR(r[1], 1e-3 / 1.0002, 1e-13);
  // Gyro norms: |(0, 0, 15)| - w_ie and |(1, 2, 10)| - w_ie (deg/h).
  const double w_ie = 15.04106687606545;  // 7.292115e-5 rad/s in deg/h
  EXPECT_NEAR(r[2], 15.0 - w_ie, 1e-9);
  EXPECT_NEAR(r[3], std::sqrt(105.0) - w_ie, 1e-9);
  // Verticals: w . u - w_ie sin 45.
  const double u1z = fz1 / std::sqrt(9.0 + fz1 * fz1);
  EXPECT_NEAR(r[4], 15.0 * u1z - w_ie * std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(r[5], 10.0 - w_ie * std::sqrt(0.5), 1e-9);
}

TEST(ImuProblem, QuadraticTermIsInvertedExactly) {
  ImuDwellData d = two_dwells();
  const double k2 = 1e-5, out = 9.9;  // N = g + K2 g^2
  d.dwells[1].accel = {0.0, 0.0, out};
  AccelCoefficients a = AccelCoefficients::ideal();
  a[K2az] = k2;
  const ImuParameters z = imu_parameters(Coefficients::ideal(1.0), a);
  const ImuProblem p(d, kSite45, z);
  Eigen::VectorXd r;
  p.evaluate(SourceSet::only_norm(), z, r);
  // The root of K2 g^2 + g - out = 0 by hand, in the form without cancellation.
  const double g = 2.0 * out / (1.0 + std::sqrt(1.0 + 4.0 * k2 * out));
  EXPECT_NEAR(r[1], g - kGamma45, 1e-12);
}

TEST(ImuProblem, ParametersRoundTripAndCanonicalMap) {
  const Coefficients g = Coefficients::paper_preset();
  AccelCoefficients a = RotationSimOptions::default_accel_truth();
  a[K2ay] = 3e-6;
  const ImuParameters z = imu_parameters(g, a);
  EXPECT_NEAR(z[6], g[Egxy] + g[Egyx], 1e-18);
  EXPECT_NEAR(z[9], g[Egxy] - g[Egyx], 1e-18);
  Coefficients g2;
  AccelCoefficients a2;
  split_imu_parameters(z, g2, a2);
  for (int i = 0; i < kNumCoefficients; ++i) EXPECT_NEAR(g2[i], g[i], 1e-15 * std::abs(g[i]));
  EXPECT_EQ(a2, a);
  const Eigen::VectorXd p = canonical_from_parameters() * z;
  for (int i = 0; i < kNumCoefficients; ++i) EXPECT_NEAR(p[i], g[i], 1e-13 * std::abs(g[i]));
  EXPECT_EQ(imu_parameter_name(10), "Egxz-Egzx");
  EXPECT_EQ(imu_parameter_name(kAccelOffset + Eazy), "Eazy");
}

// Noise-free means of the default experiment and a point near its truth.
struct Fixture {
  RotationSimOptions o = RotationSimOptions::noise_free();
  RotationSimResult sim;
  ImuParameters truth, near;
  Fixture() {
    o.means_only = true;
    sim = simulate_rotation_schedule(o);
    truth = imu_parameters(o.gyro_truth, o.accel_truth);
    near = truth;
    near[0] *= 1 + 3e-5;
    near[7] += 2e-5;
    near[10] -= 1e-5;
    near[kAccelOffset + axo] += 1e-4;
    near[kAccelOffset + Eazy] += 3e-5;
  }
};

TEST(ImuProblem, NoiseFreeResidualsVanishAtTheTruth) {
  Fixture f;
  const ImuProblem p(f.sim.means, f.o.schedule.site, f.truth);
  Eigen::VectorXd r;
  p.evaluate(SourceSet::all(), f.truth, r);
  // Accelerometer norm, gyro norm and vertical per dwell, two tilt components per turn.
  EXPECT_EQ(r.size(), 24 * 3 + 23 * 2);
  EXPECT_LT(r.head(24).cwiseAbs().maxCoeff(), 1e-12);                  // m/s^2
  EXPECT_LT(r.segment(24, 48).cwiseAbs().maxCoeff(), 1e-10);           // deg/h
  EXPECT_LT(r.tail(46).cwiseAbs().maxCoeff(), 1e-5 * units::kArcsec);  // rad (integration)
}

TEST(ImuProblem, JacobianMatchesCentralDifferences) {
  Fixture f;
  const ImuProblem p(f.sim.means, f.o.schedule.site, f.near);
  Eigen::VectorXd r;
  Eigen::MatrixXd j;
  p.evaluate(SourceSet::all(), f.near, r, &j);
  Eigen::VectorXd scale(r.size());
  ASSERT_EQ(r.size(), 24 + 48 + 46);
  scale << Eigen::VectorXd::Constant(24, 1e-6), Eigen::VectorXd::Constant(48, 1e-3),
      Eigen::VectorXd::Constant(46, 1e-6);  // a typical noise per residual kind
  for (int c = 0; c < kNumImuParameters; ++c) {
    const double h = c < 3 ? 1e-4 * f.near[c] : (c < 6 ? 1e-2 : 1e-6);
    ImuParameters lo = f.near, hi = f.near;
    lo[c] -= h;
    hi[c] += h;
    Eigen::VectorXd rl, rh;
    p.evaluate(SourceSet::all(), lo, rl);
    p.evaluate(SourceSet::all(), hi, rh);
    const Eigen::VectorXd numeric = (rh - rl) / (2 * h);
    const double err = ((j.col(c) - numeric).cwiseQuotient(scale)).cwiseAbs().maxCoeff();
    const double size = (numeric.cwiseQuotient(scale)).cwiseAbs().maxCoeff();
    EXPECT_LT(err, 1e-5 * size + 1e-9) << imu_parameter_name(c);
  }
}

TEST(ImuProblem, NormCovarianceIsTheNormPipelines) {
  // The norm rows of the joint covariance are the residual covariance of the norm-only
  // recalibration (calib/residual_noise.hpp) on the same dwell means.
  Fixture f;
  const ImuProblem p(f.sim.means, f.o.schedule.site, f.near);
  const GyroNoiseOptions gyro;
  const Eigen::MatrixXd c = p.residual_covariance(SourceSet::all(), f.near, gyro, {});
  const StaticPositions pos = testing::gyro_positions(f.sim.means);
  Coefficients g;
  AccelCoefficients a;
  split_imu_parameters(f.near, g, a);
  const Eigen::MatrixXd ref = residual_noise(pos, g, gyro).covariance;
  const Eigen::MatrixXd norm_block = c.block(24, 24, 24, 24);
  EXPECT_LT((norm_block - ref).cwiseAbs().maxCoeff(), 1e-12 * ref.cwiseAbs().maxCoeff());
  // Symmetric, positive definite, the accelerometer norms independent of the gyro noise.
  EXPECT_LT((c - c.transpose()).cwiseAbs().maxCoeff(), 1e-12 * c.cwiseAbs().maxCoeff());
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(c).info(), Eigen::Success);
  EXPECT_EQ(c.block(0, 24, 24, 24).cwiseAbs().maxCoeff(), 0.0);
}

TEST(ImuProblem, SourceSets) {
  EXPECT_EQ(SourceSet::all().name(), "norm+vertical+rotation");
  EXPECT_EQ(SourceSet::parse({"rotation", "norm"}, "--sources").name(), "norm+rotation");
  EXPECT_THROW(SourceSet::parse({"turntable"}, "--sources"), OptionError);
  EXPECT_THROW(SourceSet::parse({}, "--sources"), OptionError);
  Fixture f;
  const ImuProblem p(f.sim.means, f.o.schedule.site, f.truth);
  EXPECT_EQ(p.residual_count(SourceSet::only_norm()), 48);
  EXPECT_EQ(p.residual_count(SourceSet::parse({"rotation"}, "s")), 24 + 46);
  const auto info = p.residual_info(SourceSet::all());
  EXPECT_EQ(info[30].kind, "norm");
  EXPECT_EQ(info.back().kind, "rotation");
  EXPECT_EQ(info.back().component, 1);
}

}  // namespace
}  // namespace fogcal::calib
