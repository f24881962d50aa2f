// The navigation formats: fogcal IMU CSV, reference CSV, FRD increments text. Round trips and
// bad inputs (truncated, non-monotonic time, too short steps, NaN) naming file:line; gaps
// (missing rows) pass to the consumers.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/io/imu_csv.hpp"
#include "fogcal/io/imu_reader.hpp"
#include "fogcal/io/increments_text.hpp"
#include "fogcal/io/reference_csv.hpp"

namespace fogcal {
namespace {

namespace fs = std::filesystem;

class NavFormats : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("fogcal_nav_formats_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  // Expects an InputError whose message contains `what` (e.g. "file:line").
  template <typename Fn>
  void expect_error(Fn&& fn, const std::string& what) {
    try {
      fn();
      ADD_FAILURE() << "no InputError, expected one mentioning '" << what << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
  fs::path dir_;
};

RawImuLog small_log() {
  RawImuLog log;
  log.dt_s = 0.01;
  log.source = "mem";
  log.pos0 = Geodetic::from_degrees(45.7, 126.6, 150.0);
  log.att0 = Attitude{0.3, -0.2, 30.0};
  for (int k = 0; k < 5; ++k) log.t_s.push_back(0.01 * (k + 1));
  log.gyro = Eigen::Matrix3Xd::Random(3, 5) * 1e4;
  log.accel = Eigen::Matrix3Xd::Random(3, 5);
  return log;
}

const std::string kHead =
    "# fogcal-imu version=1 kind=rate gyro_unit=output accel_unit=mps2 dt_s=0.01\n"
    "t_s,gx,gy,gz,ax,ay,az\n";

TEST_F(NavFormats, ImuCsvRoundTrip) {
  const RawImuLog log = small_log();
  const fs::path p = dir_ / "imu.csv";
  write_imu_csv(p, log, false);
  EXPECT_TRUE(is_imu_csv(p));
  const RawImuLog back = read_imu_csv(p);
  ASSERT_EQ(back.size(), 5u);
  EXPECT_EQ(back.kind, ImuKind::rate);
  EXPECT_EQ(back.gyro_unit, GyroUnit::counts);
  EXPECT_LT((back.gyro - log.gyro).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((back.accel - log.accel).cwiseAbs().maxCoeff(), 1e-11);
  ASSERT_TRUE(back.pos0 && back.att0);
  EXPECT_NEAR(back.pos0->lat_deg(), 45.7, 1e-12);
  EXPECT_DOUBLE_EQ(back.att0->yaw_deg, 30.0);
  // Refuses to overwrite without force.
  EXPECT_THROW(write_imu_csv(p, log, false), InputError);
  EXPECT_NO_THROW(write_imu_csv(p, log, true));
}

TEST_F(NavFormats, ImuCsvWithAByteOrderMarkIsReadAndDetected) {
  const fs::path p = dir_ / "bom_imu.csv";
  {
    std::ofstream out(p, std::ios::binary);
    out << "\xEF\xBB\xBF" << kHead << "0.01,1,2,3,4,5,6\r\n0.02,1,2,3,4,5,6\r\n";
  }
  EXPECT_TRUE(is_imu_csv(p));
  EXPECT_EQ(detect_imu_format(p), ImuFormat::imu_csv);
  const RawImuLog back = read_imu_log(p);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_DOUBLE_EQ(back.gyro(2, 1), 3.0);
}

TEST_F(NavFormats, ImuCsvBadInputsNameTheLine) {
  const std::string ok = "0.01,1,2,3,0,0,9.8\n";
  expect_error([&] { read_imu_csv(write("a.csv", kHead + ok + "0.02,1,2,3,0,0\n")); }, "a.csv:4");
  expect_error(
      [&] {
        read_imu_csv(write("b.csv", kHead + ok + "0.02,1,2,3,0,0,9.8\n0.02,1,2,3,0,0,9.8\n"));
      },
      "b.csv:5");
  // A step much shorter than the interval is refused; a gap (missing rows) is passed on to the
  // consumers, which judge it (calibrate reports it, navigate refuses or bridges it).
  expect_error([&] { read_imu_csv(write("c.csv", kHead + ok + "0.013,1,2,3,0,0,9.8\n")); },
               "c.csv:4");
  EXPECT_EQ(read_imu_csv(write("g.csv", kHead + ok + "0.05,1,2,3,0,0,9.8\n")).size(), 2u);
  expect_error([&] { read_imu_csv(write("d.csv", kHead + ok + "0.02,nan,2,3,0,0,9.8\n")); },
               "d.csv:4");
  expect_error([&] { read_imu_csv(write("e.csv", kHead + ok + "0.02,1,2,3,0,0,9.8e")); },
               "e.csv:4");
  expect_error([&] { read_imu_csv(write("f.csv", "t_s,gx,gy,gz,ax,ay,az\n" + ok)); }, "f.csv:1");
  expect_error(
      [&] {
        read_imu_csv(
            write("g.csv", "# fogcal-imu kind=rate gyro_unit=rad accel_unit=mps2 dt_s=0.01\n" +
                               std::string("t_s,gx,gy,gz,ax,ay,az\n") + ok));
      },
      "kind=rate does not go with gyro_unit=rad");
  expect_error([&] { read_imu_csv(write("h.csv", kHead)); }, "no samples");
  expect_error(
      [&] {
        read_imu_csv(write("i.csv",
                           "# fogcal-imu kind=rate gyro_unit=output accel_unit=mps2 dt_s=0.01 "
                           "colour=blue\nt_s,gx,gy,gz,ax,ay,az\n" +
                               ok));
      },
      "unknown key 'colour'");
  expect_error([&] { read_imu_csv(dir_ / "missing.csv"); }, "missing.csv");
  // A truncated last line (no newline, short) is named as such.
  expect_error([&] { read_imu_csv(write("j.csv", kHead + ok + "0.02,1,2")); }, "truncated");
}

TEST_F(NavFormats, ReferenceCsvRoundTripAndInterpolation) {
  TrajectoryLog r("mem", false, true);
  const double lat[3] = {30.0, 30.001, 30.002};
  const double lon[3] = {120.0, 120.0, 120.004};
  const double yaw[3] = {179.0, -179.0, -178.0};
  for (int k = 0; k < 3; ++k) {
    r.append({double(k), Geodetic::from_degrees(lat[k], lon[k], 10.0 + k), Eigen::Vector3d::Zero(),
              Attitude{0, 0, yaw[k]}});
  }
  EXPECT_THROW(r.append({1.0, Geodetic{}, Eigen::Vector3d::Zero(), Attitude{}}), InputError);
  const fs::path p = dir_ / "ref.csv";
  write_reference_csv(p, r, false);
  const TrajectoryLog b = read_reference_csv(p);
  ASSERT_EQ(b.size(), 3u);
  EXPECT_NEAR(b[2].pos.lat_deg(), 30.002, 1e-12);
  EXPECT_FALSE(b.has_velocity());
  ASSERT_TRUE(b.has_attitude());
  EXPECT_NEAR(b.position_at(1.5).lon_deg(), 120.002, 1e-12);
  EXPECT_NEAR(b.position_at(-5.0).lat_deg(), 30.0, 1e-12);  // clamped
  // Yaw interpolates across +-180 the short way.
  EXPECT_NEAR(std::abs(b.attitude_at(0.5).yaw_deg), 180.0, 1e-9);
  // `t` is accepted for `t_s`.
  const TrajectoryLog c =
      read_reference_csv(write("t.csv", "t,lat_deg,lon_deg,h_m\n0,1,2,3\n1,1,2,3\n"));
  EXPECT_EQ(c.size(), 2u);
}

TEST_F(NavFormats, ReferenceCsvBadInputs) {
  expect_error(
      [&] { read_reference_csv(write("a.csv", "t_s,lat_deg,lon_deg,h_m\n0,1,2,3\n0,1,2,3\n")); },
      "a.csv:3");
  expect_error([&] { read_reference_csv(write("b.csv", "t_s,lat_deg,lon_deg,h_m\n0,91,2,3\n")); },
               "b.csv:2");
  expect_error(
      [&] { read_reference_csv(write("c.csv", "t_s,lat_deg,lon_deg,h_m,ve_mps\n0,1,2,3,4\n")); },
      "go together");
  expect_error([&] { read_reference_csv(write("d.csv", "lat_deg,lon_deg,h_m\n1,2,3\n")); },
               "time column");
}

TEST_F(NavFormats, IncrementsTextConvertsFrdToRfu) {
  // FRD: x forward, y right, z down -> RFU (right, forward, up).
  const fs::path p = write("inc.txt",
                           "# t dth dv\n"
                           "0.005 1e-6 2e-6 3e-6 0.1 0.2 -0.049\n"
                           "0.010 1e-6 2e-6 3e-6 0.1 0.2 -0.049\n"
                           "0.015 1e-6 2e-6 3e-6 0.1 0.2 -0.049\n");
  const ImuLog log = read_increments_text(p);
  ASSERT_EQ(log.size(), 3u);
  EXPECT_DOUBLE_EQ(log.dt_s, 0.005);
  EXPECT_DOUBLE_EQ(log.dtheta_rad(0, 0), 2e-6);   // right = FRD y
  EXPECT_DOUBLE_EQ(log.dtheta_rad(1, 0), 1e-6);   // forward = FRD x
  EXPECT_DOUBLE_EQ(log.dtheta_rad(2, 0), -3e-6);  // up = -FRD z
  EXPECT_DOUBLE_EQ(log.dv_mps(2, 1), 0.049);
  // Round trip through the writer.
  const fs::path q = dir_ / "back.txt";
  write_increments_text(q, log, false);
  const ImuLog back = read_increments_text(q);
  EXPECT_TRUE(back.dtheta_rad == log.dtheta_rad);
  EXPECT_TRUE(back.dv_mps == log.dv_mps);
}

TEST_F(NavFormats, IncrementsTextBadInputs) {
  const std::string ok = "0.01 0 0 0 0 0 -0.098\n0.02 0 0 0 0 0 -0.098\n";
  expect_error([&] { read_increments_text(write("a.txt", ok + "0.02 0 0 0 0 0 -0.098\n")); },
               "a.txt:3");
  expect_error([&] { read_increments_text(write("b.txt", ok + "0.022 0 0 0 0 0 -0.098\n")); },
               "b.txt:3");
  EXPECT_EQ(read_increments_text(write("g.txt", ok + "0.05 0 0 0 0 0 -0.098\n")).size(), 3u);
  expect_error([&] { read_increments_text(write("c.txt", ok + "0.03 0 inf 0 0 0 -0.098\n")); },
               "c.txt:3");
  expect_error([&] { read_increments_text(write("d.txt", ok + "0.03 0 0 0 0")); }, "truncated");
}

}  // namespace
}  // namespace fogcal
