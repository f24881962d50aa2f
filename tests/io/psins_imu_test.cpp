#include "fogcal/io/psins_imu.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"
#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/imu_samples.hpp"
#include "fogcal/io/static_data.hpp"
#include "io_test_util.hpp"

namespace fogcal {
namespace {

using testing::write_scratch;

const char* kLog = FOGCAL_SHARED_DIR "/data/psins/lasergyro.imu";

TEST(PsinsImu, ReadsTheRealRlgLog) {
  if (!std::filesystem::exists(kLog)) GTEST_SKIP() << "no " << kLog << " (../shared/data)";
  const ImuLog log = read_psins_imu(kLog);
  ASSERT_EQ(log.size(), 184718u);
  EXPECT_DOUBLE_EQ(log.dt_s, 0.01);
  EXPECT_NEAR(log.pos0->lat_deg(), 34.246048, 1e-9);
  EXPECT_NEAR(*log.gravity_mps2, 9.780327, 1e-12);
  const Eigen::Vector3d mean_rate_dph = log.dtheta_rad.rowwise().mean() / log.dt_s / units::kDph;
  // shared/data/README.md: mean rate [-12.27, 0.44, 8.36] deg/h, norm 14.85.
  EXPECT_NEAR(mean_rate_dph[0], -12.27, 0.02);
  EXPECT_NEAR(mean_rate_dph[1], 0.44, 0.02);
  EXPECT_NEAR(mean_rate_dph[2], 8.36, 0.02);
  EXPECT_NEAR(mean_rate_dph.norm() / wgs84::kEarthRateDph, 1.0, 0.03);
  const Eigen::Vector3d f = log.dv_mps.rowwise().mean() / log.dt_s;
  EXPECT_NEAR(f.norm(), 9.7955, 0.001);
}

TEST(PsinsImu, WriteReadRoundTrip) {
  ImuLog log;
  log.dt_s = 0.01;
  log.dtheta_rad = Eigen::Matrix3Xd::Constant(3, 50, 1e-6);
  log.dv_mps = Eigen::Matrix3Xd::Constant(3, 50, 0.098);
  for (int k = 0; k < 50; ++k) log.t_s.push_back(0.01 * (k + 1));
  const auto p = testing::scratch_dir("io") / "rt.imu";
  write_psins_imu(p, log, true);
  const ImuLog back = read_psins_imu(p);
  ASSERT_EQ(back.size(), 50u);
  // Rounding with carry: the summed angle is exact to one count.
  EXPECT_NEAR(back.dtheta_rad.sum(), log.dtheta_rad.sum(), 3 * 0.1 * units::kArcsec);
}

TEST(PsinsImu, BadInputs) {
  const std::string head = "% c\n0 0 0 0 0 0\n34 108 380 0 10 9.78\n0.1 0.1 0.1 125 125 125\n";
  EXPECT_THROW(read_psins_imu("/no/such.imu"), InputError);
  EXPECT_THROW(read_psins_imu(write_scratch("h.imu", "% c\n0 0 0 0 0 0\n")), InputError);
  try {
    read_psins_imu(write_scratch("t.imu", head + "1 2 3 4 5 6\n1 2 3"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.imu:6"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_psins_imu(write_scratch("n.imu", head + "1 2 nan 4 5 6\n")), InputError);
  EXPECT_THROW(
      read_psins_imu(write_scratch(
          "z.imu", "0 0 0 0 0 0\n34 108 380 0 0 9.78\n0.1 0.1 0.1 125 125 125\n1 2 3 4 5 6\n")),
      InputError);
  EXPECT_THROW(read_psins_imu(write_scratch("e.imu", head)), InputError);
}

TEST(PsinsImu, ATimeColumnMakesMissingRowsVisible) {
  // 7 fields per sample row: the 7th is the time, s (10 ms steps; rows 4 and 5 missing).
  const std::string head = "% c\n0 0 0 0 0 0\n34 108 380 0 10 9.78\n0.1 0.1 0.1 125 125 125\n";
  std::string rows;
  for (int k : {1, 2, 3, 6, 7, 8}) rows += fmt::format("1 2 3 4 5 6 {}\n", 0.01 * k);
  const ImuLog log = read_psins_imu(write_scratch("timed.imu", head + rows));
  ASSERT_EQ(log.size(), 6u);
  EXPECT_DOUBLE_EQ(log.t_s[3], 0.06);
  const std::vector<TimeGap> gaps = find_time_gaps(log.t_s, log.dt_s);
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_EQ(gaps[0].missing, 2u);
  EXPECT_EQ(gaps[0].index, 3u);
  // Without it the rows are taken as back to back: t0 + k dt.
  const ImuLog plain =
      read_psins_imu(write_scratch("plain.imu", head + "1 2 3 4 5 6\n1 2 3 4 5 6\n"));
  EXPECT_DOUBLE_EQ(plain.t_s[1], 0.02);
  // One layout per file; a time that does not advance is refused.
  try {
    read_psins_imu(write_scratch("mixed.imu", head + "1 2 3 4 5 6 0.01\n1 2 3 4 5 6\n"));
    FAIL() << "mixed rows accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mixed.imu:6: expected 7 fields, found 6"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(
      read_psins_imu(write_scratch("back.imu", head + "1 2 3 4 5 6 0.02\n1 2 3 4 5 6 0.01\n")),
      InputError);
}

TEST(PsinsImu, BinaryLogsPassGapsToTheirConsumers) {
  ImuLog log;
  log.dt_s = 0.01;
  log.dtheta_rad = Eigen::Matrix3Xd::Constant(3, 40, 1e-6);
  log.dv_mps = Eigen::Matrix3Xd::Constant(3, 40, 0.098);
  for (int k = 0; k < 40; ++k) log.t_s.push_back(0.01 * (k + 1 + (k >= 20 ? 500 : 0)));
  const auto p = testing::scratch_dir("io") / "gap.bin";
  write_psins_binary(p, log, 8, true);
  const RawImuLog back = read_imu_log(p, ImuFormat::psins_bin64);
  ASSERT_EQ(back.size(), 40u);
  const std::vector<TimeGap> gaps = find_time_gaps(back.t_s, back.dt_s);
  ASSERT_EQ(gaps.size(), 1u);
  EXPECT_EQ(gaps[0].missing, 500u);
  EXPECT_NE(describe_time_gaps(gaps).find("misses 500 row(s) in 1 gap(s)"), std::string::npos);
  // A step shorter than half the interval is still a fault of the file.
  log.t_s[30] = log.t_s[29] + 0.001;
  write_psins_binary(p, log, 8, true);
  EXPECT_THROW(read_imu_log(p, ImuFormat::psins_bin64), InputError);
}

TEST(PsinsImu, SingleAttitudeLogIsNotMultiPosition) {
  if (!std::filesystem::exists(kLog)) GTEST_SKIP() << "no " << kLog << " (../shared/data)";
  // The RLG log is quasi-static at one attitude: its segments cannot determine coefficients.
  const StaticPositions p = load_static_data(kLog).positions;
  EXPECT_GE(p.size(), 9);
  EXPECT_LT(p.quadric_rank(), 9);
  EXPECT_THROW(p.check_determinable(kLog), InputError);
}

}  // namespace
}  // namespace fogcal
