// Body axes mapped onto fogcal's (io/axes_map.hpp): parsing, the handedness check, and the
// map applied as v_fogcal = M v_file.
#include "fogcal/io/axes_map.hpp"

#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/attitude.hpp"
#include "fogcal/io/imu_reader.hpp"

namespace fogcal::axes_map_test {
namespace {

std::string option_error(const std::string& text) {
  try {
    (void)parse_axes_map(text, "axes_map");
  } catch (const OptionError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no OptionError for " << text;
  return "";
}

TEST(AxesMap, FrdToFogcalsFrameSwapsXyAndNegatesZ) {
  const AxesMap m = parse_axes_map("y,x,-z", "axes_map");
  EXPECT_FALSE(m.identity());
  EXPECT_EQ(m.determinant(), 1.0);
  EXPECT_EQ(m.text(), "y,x,-z");
  // Forward 1, right 2, down 3 (FRD) is right 2, forward 1, up -3 (RFU).
  EXPECT_EQ(m.apply({1.0, 2.0, 3.0}), Eigen::Vector3d(2.0, 1.0, -3.0));
  Eigen::MatrixXd rows(2, 3);
  rows << 1, 2, 3, 4, 5, 6;
  m.apply_rows(rows);
  Eigen::MatrixXd expected(2, 3);
  expected << 2, 1, -3, 5, 4, -6;
  EXPECT_EQ(rows, expected);
  EXPECT_TRUE(parse_axes_map("x,y,z", "axes_map").identity());
  EXPECT_TRUE(parse_axes_map(" +x, y ,z", "axes_map").identity());
  // A cyclic permutation and two negations are rotations too.
  EXPECT_EQ(parse_axes_map("z,x,y", "axes_map").determinant(), 1.0);
  EXPECT_EQ(parse_axes_map("-x,-y,z", "axes_map").apply({1, 2, 3}), Eigen::Vector3d(-1, -2, 3));
}

TEST(AxesMap, MirrorsAndMalformedMapsAreRefused) {
  for (const std::string mirror : {"y,x,z", "x,y,-z", "-x,-y,-z", "z,y,x"}) {
    const std::string e = option_error(mirror);
    EXPECT_NE(e.find("mirrors the frame (determinant -1"), std::string::npos) << mirror << e;
    EXPECT_NE(e.find("axes_map"), std::string::npos) << e;
  }
  EXPECT_NE(option_error("x,y").find("2 entries"), std::string::npos);
  EXPECT_NE(option_error("x,x,z").find("axis x given twice"), std::string::npos);
  EXPECT_NE(option_error("x,y,w").find("unknown axis 'w'"), std::string::npos);
  EXPECT_NE(option_error("x,y,--z").find("unknown axis"), std::string::npos);
}

TEST(AxesMap, AMappedReaderPermutesEveryChunkAndTheInitialAttitude) {
  RawImuLog log;
  log.source = "memory";
  log.dt_s = 0.01;
  log.att0 = Attitude{10.0, -20.0, 30.0};
  log.t_s = {0.01, 0.02, 0.03};
  log.gyro.resize(3, 3);
  log.accel.resize(3, 3);
  log.gyro << 1, 4, 7, 2, 5, 8, 3, 6, 9;
  log.accel = -2.0 * log.gyro;
  const AxesMap m = parse_axes_map("y,x,-z", "axes_map");
  const std::unique_ptr<ImuReader> r = map_axes(memory_imu_reader(log), m);
  ImuChunk c;
  std::size_t n = 0;
  while (r->read(c, 2)) {
    for (std::size_t k = 0; k < c.size(); ++k, ++n) {
      const auto i = static_cast<Eigen::Index>(k), j = static_cast<Eigen::Index>(n);
      EXPECT_EQ(c.t_s[k], log.t_s[n]);
      EXPECT_EQ(Eigen::Vector3d(c.gyro.col(i)), m.apply(log.gyro.col(j)));
      EXPECT_EQ(Eigen::Vector3d(c.accel.col(i)), m.apply(log.accel.col(j)));
    }
    EXPECT_EQ(r->samples_read(), n);
  }
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(r->fraction_read(), 1.0);
  // The same body vector lands on the same navigation vector in either frame.
  ASSERT_TRUE(r->header().att0);
  const Eigen::Vector3d v(0.3, -0.5, 0.8);
  EXPECT_LT(
      (dcm_from_attitude(*r->header().att0) * m.apply(v) - dcm_from_attitude(*log.att0) * v).norm(),
      1e-12);
  // The identity: the reader itself.
  auto plain = memory_imu_reader(log);
  ImuReader* const p = plain.get();
  EXPECT_EQ(map_axes(std::move(plain), AxesMap{}).get(), p);
}

}  // namespace
}  // namespace fogcal::axes_map_test
