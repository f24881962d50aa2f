#include "fogcal/calib/transition_integration.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/rotation.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/sim/rotation_schedule.hpp"

namespace fogcal::calib {
namespace {

using units::kDeg;
using units::kDph;

// Angle between two rotations, rad.
double rotation_distance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// Rates (deg/h, identity coefficients) of a constant-rate turn about `axis`.
Eigen::Matrix3Xd constant_turn(const Eigen::Vector3d& axis, double angle_rad, int samples) {
  Eigen::Matrix3Xd g(3, samples + 1);
  g.col(0).setZero();
  const double dt = 0.01;
  for (int i = 1; i <= samples; ++i) g.col(i) = axis * (angle_rad / (samples * dt) / kDph);
  return g;
}

CompensationMap<double> identity_map() {
  const Coefficients c = Coefficients::ideal(1.0);
  return make_compensation_map(c.data());
}

TEST(TransitionIntegration, ConstantSingleAxisTurnIsTheClosedFormRotation) {
  // 90 deg about x in 300 samples: no coning, the closed form is R_x(90 deg) exactly.
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const TransitionRotation r =
      integrate_transition(constant_turn(x, 90 * kDeg, 300), 0.01, identity_map(), false);
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(90 * kDeg, x).toRotationMatrix();
  EXPECT_LT(rotation_distance(r.rotation, expected), 1e-13);
  EXPECT_DOUBLE_EQ(r.duration_s, 3.0);
}

TEST(TransitionIntegration, ScheduleTurnWithEarthRateMatchesTheTrueAttitudes) {
  // A smooth 90 deg turn at up to 90 deg/s on the rotating Earth: the integrated inertial
  // rotation, with the Earth's rotation removed as in the calibration, must be C_k^T C_{k+1}.
  RotationScheduleOptions o;
  o.dwell_s = 2.0;
  o.min_rate_dps = o.max_rate_dps = 90.0;
  const RotationSchedule s = make_rotation_schedule(o);
  const std::size_t first = s.dwell_start[0] + s.dwell_samples - 5;  // inside dwell 0
  const std::size_t last = s.dwell_start[1] + 5;                     // inside dwell 1
  Eigen::Matrix3Xd g(3, static_cast<Eigen::Index>(last - first + 1));
  Eigen::Vector3d dth, dv;
  int dwell = 0;
  for (std::size_t i = first - 1; i < last; ++i) {
    s.increments(i, dth, dv, dwell);
    g.col(static_cast<Eigen::Index>(i - first + 1)) = dth / (s.dt_s() * kDph);
  }
  const TransitionRotation r = integrate_transition(g, s.dt_s(), identity_map(), false);
  const Eigen::Vector3d w = s.c_bn[0].transpose() * earth_rate_enu(s.site.lat_rad);
  const Eigen::Matrix3d earth =
      Eigen::AngleAxisd(-w.norm() * r.duration_s, w.normalized()).toRotationMatrix();
  const Eigen::Matrix3d expected = s.c_bn[0].transpose() * s.c_bn[1];
  EXPECT_LT(rotation_distance(earth * r.rotation, expected), 1e-10);  // 2e-5 arcsec
  // Without the removal the Earth's ~15 deg/h over the transition shows.
  EXPECT_GT(rotation_distance(r.rotation, expected), 0.5 * w.norm() * r.duration_s);
}

TEST(TransitionIntegration, LeftJacobianMapsPerturbations) {
  const Eigen::Vector3d phi(0.3, -0.2, 0.5), d(1e-6, 2e-6, -1.5e-6);
  const Eigen::Matrix3d lhs = quaternion_from_rotation_vector(phi + d).toRotationMatrix();
  const Eigen::Matrix3d rhs =
      quaternion_from_rotation_vector(so3_left_jacobian(phi) * d).toRotationMatrix() *
      quaternion_from_rotation_vector(phi).toRotationMatrix();
  EXPECT_LT((lhs - rhs).norm(), 1e-11);
  EXPECT_LT((so3_left_jacobian(Eigen::Vector3d(1e-7, 0, 0)) - Eigen::Matrix3d::Identity()).norm(),
            1e-7);
}

TEST(TransitionIntegration, SensitivitiesMatchFiniteDifferences) {
  // A two-axis manoeuvre (coning present) through a non-trivial compensation map.
  const int n = 200;
  Eigen::Matrix3Xd g(3, n + 1);
  for (int i = 0; i <= n; ++i) {
    const double t = 0.01 * i;
    g.col(i) = 645.0 * Eigen::Vector3d(40.0 * std::sin(2.0 * t), 30.0 * std::cos(3.0 * t), 15.0) *
               3600.0;  // counts of ~40 deg/s
  }
  Coefficients c = Coefficients::paper_preset();
  const TransitionRotation r = integrate_transition(g, 0.01, make_compensation_map(c.data()), true);
  for (int p = 0; p < kNumCoefficients; ++p) {
    const double h = p <= Kgz ? 1e-4 * c[p] : (p <= wzo ? 1.0 : 1e-6);
    Coefficients lo = c, hi = c;
    lo[p] -= h;
    hi[p] += h;
    const Eigen::Matrix3d qlo =
        integrate_transition(g, 0.01, make_compensation_map(lo.data()), false).rotation;
    const Eigen::Matrix3d qhi =
        integrate_transition(g, 0.01, make_compensation_map(hi.data()), false).rotation;
    // Left perturbation: (I + [dpsi x]) Q -> dpsi = vee(dQ Q^T).
    const Eigen::Matrix3d dq = (qhi - qlo) / (2 * h) * r.rotation.transpose();
    const Eigen::Vector3d numeric(dq(2, 1), dq(0, 2), dq(1, 0));
    // The analytic column: dpsi/dM dM/dp - rate_sensitivity db/dp, by Jets of the map.
    Eigen::Matrix<double, 9, 1> dM;
    Eigen::Vector3d db;
    {
      Coefficients a = c, b = c;
      a[p] -= h;
      b[p] += h;
      const auto ma = make_compensation_map(a.data()), mb = make_compensation_map(b.data());
      for (int i = 0; i < 9; ++i) dM[i] = (mb.M[i] - ma.M[i]) / (2 * h);
      for (int i = 0; i < 3; ++i) db[i] = (mb.b[i] - ma.b[i]) / (2 * h);
    }
    const Eigen::Vector3d analytic = r.d_dM * dM - r.rate_sensitivity * db;
    EXPECT_LT((analytic - numeric).norm(), 1e-6 * numeric.norm() + 1e-12)
        << kCoefficientNames[static_cast<std::size_t>(p)] << " analytic " << analytic.transpose()
        << " numeric " << numeric.transpose();
  }
}

TEST(TransitionIntegration, WhiteNoiseCovarianceOfAStaticWindow) {
  // At rest: Cov(dpsi) = N^2 T I (rad^2) for white rate noise of density N^2 on every axis.
  Eigen::Matrix3Xd g = Eigen::Matrix3Xd::Zero(3, 501);
  const double n_dph = 0.03;  // (deg/h) sqrt(s)
  const TransitionRotation r =
      integrate_transition(g, 0.01, identity_map(), true, Eigen::Vector3d::Constant(n_dph * n_dph));
  const double expected = n_dph * n_dph * kDph * kDph * 5.0;
  EXPECT_NEAR(r.white_covariance(0, 0), expected, 1e-9 * expected);
  EXPECT_NEAR(r.white_covariance(1, 2), 0.0, 1e-12 * expected);
  // A constant rate error of 1 deg/h for 5 s turns the body by 5 deg/h s.
  EXPECT_NEAR(r.rate_sensitivity(2, 2), 5.0 * kDph, 1e-12);
}

}  // namespace
}  // namespace fogcal::calib
