#include "fogcal/sim/rotation_schedule.hpp"

#include <cmath>
#include <set>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal {
namespace {

using units::kDeg;

TEST(RotationSchedule, CubeTourVisitsThe24AttitudesByQuarterTurnsAboutBodyAxes) {
  const std::vector<Eigen::Matrix3d> tour = cube_tour();
  ASSERT_EQ(tour.size(), 24u);
  std::set<std::vector<long>> seen;
  std::array<int, 3> per_axis{};
  int vertical = 0;
  for (std::size_t k = 0; k < tour.size(); ++k) {
    std::vector<long> key;
    for (int i = 0; i < 9; ++i) key.push_back(std::lround(tour[k].data()[i]));
    seen.insert(key);
    EXPECT_LT((tour[k] * tour[k].transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
    EXPECT_NEAR(tour[k].determinant(), 1.0, 1e-15);
    if (k == 0) continue;
    const Eigen::AngleAxisd aa(tour[k - 1].transpose() * tour[k]);
    EXPECT_NEAR(aa.angle(), 90 * kDeg, 1e-12);
    Eigen::Index axis = 0;
    EXPECT_NEAR(aa.axis().cwiseAbs().maxCoeff(&axis), 1.0, 1e-12) << "not a body axis";
    ++per_axis[static_cast<std::size_t>(axis)];
    if (std::abs(tour[k - 1](2, axis)) > 0.5) ++vertical;  // about the up axis
  }
  EXPECT_EQ(seen.size(), 24u) << "an attitude is visited twice";
  EXPECT_EQ(tour[0], Eigen::Matrix3d::Identity());
  // Balanced: every axis turned about at least 6 of the 23 times; most turns tilt.
  for (int n : per_axis) EXPECT_GE(n, 6);
  EXPECT_LE(vertical, 3);
}

TEST(RotationSchedule, TurnProfileIsSmoothAndWithinTheRates) {
  RotationScheduleOptions o;
  o.dwell_s = 1.0;
  const RotationSchedule s = make_rotation_schedule(o);
  ASSERT_EQ(s.turns.size(), 23u);
  for (const Turn& t : s.turns) {
    const double peak = t.peak_rate_rad_s / kDeg;
    EXPECT_GE(peak, 10.0);
    EXPECT_LE(peak, 90.0);
    const double T = t.duration_s(), h = 1e-6;
    EXPECT_NEAR(t.angle_at(T), t.angle_rad, 1e-15);
    // Rate ~0 at both ends (cosine ramps), the peak in between.
    EXPECT_LT((t.angle_at(h) - t.angle_at(0)) / h, 1e-3 * t.peak_rate_rad_s);
    EXPECT_LT((t.angle_at(T) - t.angle_at(T - h)) / h, 1e-3 * t.peak_rate_rad_s);
    EXPECT_NEAR((t.angle_at(T / 2 + h) - t.angle_at(T / 2 - h)) / (2 * h), t.peak_rate_rad_s,
                1e-6 * t.peak_rate_rad_s);
  }
}

TEST(RotationSchedule, IncrementsCarryTheAttitudeFromDwellToDwell) {
  // Integrating the ideal body rates (turn + Earth) by small steps reproduces the attitude
  // change; the turn part of the increments sums to the turn angle exactly.
  RotationScheduleOptions o;
  o.dwell_s = 0.5;
  const RotationSchedule s = make_rotation_schedule(o);
  for (int k = 0; k < 3; ++k) {
    const auto ks = static_cast<std::size_t>(k);
    double turned = 0.0;
    Eigen::Vector3d dth, dv;
    int dwell = 0;
    for (std::size_t i = s.turn_start[ks]; i < s.dwell_start[ks + 1]; ++i) {
      s.increments(i, dth, dv, dwell);
      EXPECT_EQ(dwell, -1);
      turned += dth.dot(s.turns[ks].axis);
      // Specific force of a static site: gravity, whatever the attitude (the mean of a vector
      // turning by w dt within the sample is shorter by (w dt)^2 / 24 at most).
      EXPECT_NEAR(dv.norm() / s.dt_s(), normal_gravity(s.site), 2e-5 * normal_gravity(s.site));
    }
    // The Earth rate's component along the turn axis is unchanged by the turn.
    const Eigen::Vector3d w0 = s.c_bn[ks].transpose() * earth_rate_enu(s.site.lat_rad);
    const double span = static_cast<double>(s.dwell_start[ks + 1] - s.turn_start[ks]) * s.dt_s();
    EXPECT_NEAR(turned, 90 * kDeg + w0.dot(s.turns[ks].axis) * span, 1e-13);
    EXPECT_LT((s.attitude_after(s.dwell_start[ks + 1]) - s.c_bn[ks + 1]).norm(), 1e-14);
    s.increments(s.dwell_start[ks + 1], dth, dv, dwell);
    EXPECT_EQ(dwell, k + 1);
    const Eigen::Vector3d w = s.c_bn[ks + 1].transpose() * earth_rate_enu(s.site.lat_rad);
    EXPECT_LT((dth - w * s.dt_s()).norm(), 1e-20);
  }
}

TEST(RotationSchedule, UserAttitudesAndBadOptions) {
  RotationScheduleOptions o;
  o.attitudes = {{0, 0, 0}, {0, 45, 0}, {30, 45, 60}};
  const RotationSchedule s = make_rotation_schedule(o);
  EXPECT_EQ(s.dwells(), 3);
  EXPECT_NEAR(s.turns[0].angle_rad, 45 * kDeg, 1e-12);
  o.attitudes = {{0, 0, 0}, {0, 0, 0}};
  EXPECT_THROW(make_rotation_schedule(o), OptionError);
  o.attitudes.clear();
  o.dwell_s = 300.005;  // not a whole number of samples
  EXPECT_THROW(make_rotation_schedule(o), OptionError);
  o.dwell_s = 300;
  o.max_rate_dps = 5;  // below the minimum
  EXPECT_THROW(make_rotation_schedule(o), OptionError);
}

}  // namespace
}  // namespace fogcal
