// The real PSINS ring-laser-gyro log (Gongmin Yan, NWPU, BSD-2; shared/data/README.md):
// Earth-rate sanity, coarse alignment, the latitude from the sensors, and a navigation run.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/psins_imu.hpp"
#include "fogcal/nav/alignment.hpp"
#include "fogcal/nav/navigate.hpp"

namespace fogcal::nav {
namespace {

using units::kDeg;

constexpr const char* kLog = FOGCAL_SHARED_DIR "/data/psins/lasergyro.imu";

const ImuLog& rlg_log() {
  static const ImuLog log = read_psins_imu(kLog);
  return log;
}

// The real log lives in ../shared/data, beside the clone, not in it: skip without it.
#define SKIP_WITHOUT_RLG_LOG() \
  if (!std::filesystem::exists(kLog)) GTEST_SKIP() << "no " << kLog

TEST(RlgLog, MeanRateNormIsTheEarthRate) {
  SKIP_WITHOUT_RLG_LOG();
  const ImuLog& log = rlg_log();
  ASSERT_EQ(log.size(), 184718u);
  const double T = log.t_s.back() - log.t_s.front() + log.dt_s;
  const Eigen::Vector3d w = log.dtheta_rad.rowwise().sum() / T;
  const double ratio = w.norm() / wgs84::kEarthRate;
  EXPECT_GT(ratio, 0.97);
  EXPECT_LT(ratio, 1.01);
}

TEST(RlgLog, CoarseAlignmentAndLatitudeFromTheSensors) {
  SKIP_WITHOUT_RLG_LOG();
  const ImuLog& log = rlg_log();
  AlignmentOptions o;
  o.method = AlignmentMethod::static_coarse;
  o.align_s = log.dt_s * static_cast<double>(log.size());
  const AlignmentResult r = align(log, *log.pos0, o);
  EXPECT_NEAR(r.attitude.pitch_deg, 0.9, 0.15);
  EXPECT_NEAR(r.attitude.roll_deg, 0.4, 0.15);
  EXPECT_NEAR(r.attitude.yaw_deg, -89.0, 2.0);
  EXPECT_NEAR(r.lat_est_deg, 34.246, 1.0);
  EXPECT_NEAR(r.mean_specific_force_mps2.norm(), 9.7955, 0.002);
}

TEST(RlgLog, NavigatesWithItsOwnIncrements) {
  SKIP_WITHOUT_RLG_LOG();
  // Quasi-static with disturbances: a short self-aligned run stays within a few km.
  NavigateOptions o;
  o.alignment.align_s = 300.0;
  o.max_duration_s = 600.0;
  const NavigateResult r = navigate(rlg_log(), o);
  EXPECT_EQ(r.error_reference, "start position");
  EXPECT_NEAR(r.duration_s, 600.0, 0.02);
  EXPECT_LT(r.errors.final_m, 5000.0) << r.summary();
  EXPECT_NEAR(r.alignment.attitude.yaw_deg, -89.0, 3.0);
}

}  // namespace
}  // namespace fogcal::nav
