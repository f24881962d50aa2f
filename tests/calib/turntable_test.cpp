#include "fogcal/calib/turntable.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "calib_test_util.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/model/fog_model.hpp"
#include "fogcal/sim/attitudes.hpp"

namespace fogcal::calib {
namespace {

TEST(Turntable, ExactWithKnownAttitudes) {
  const Coefficients truth = testing::drifted_truth();  // all 12, antisymmetric parts included
  const StaticPositions data = testing::noise_free_positions(truth);
  const TurntableResult res = calibrate_turntable(data);
  for (int i = 0; i < kNumCoefficients; ++i) {
    EXPECT_NEAR(res.coefficients[i], truth[i], 1e-9 * std::max(std::abs(truth[i]), 1e-3))
        << kCoefficientNames[i];
  }
  EXPECT_LT(res.residual_rms, 1e-9);
  EXPECT_EQ(res.rows, 24);
}

TEST(Turntable, TwelvePositionsAndRateRows) {
  const Coefficients truth = testing::drifted_truth();
  const StaticPositions data = testing::noise_free_positions(truth, cube_attitudes_12());
  TurntableOptions o;
  for (int axis = 0; axis < 3; ++axis) {
    for (double s : {-1.0, 1.0}) {
      RateTableRow row;
      row.input_dph = Eigen::Vector3d::Zero();
      row.input_dph[axis] = s * 100.0 * 3600.0;  // +-100 deg/s
      row.N = fog_output(truth, row.input_dph);
      o.rate_rows.push_back(row);
    }
  }
  const TurntableResult res = calibrate_turntable(data, o);
  EXPECT_EQ(res.rows, 18);
  // Rate rows of 360000 deg/h beside 15 deg/h Earth rate: the design is less well
  // conditioned, so the round-off floor of the bias is higher (a few 1e-11 deg/h).
  for (int i = 0; i < kNumCoefficients; ++i) {
    EXPECT_NEAR(res.coefficients[i], truth[i], 1e-8 * std::max(std::abs(truth[i]), 1e-3));
  }
}

TEST(Turntable, DegenerateAndMissingInputsRefused) {
  std::vector<Attitude> flat;
  for (int i = 0; i < 24; ++i) flat.push_back(Attitude{0.0, 0.0, 0.0});
  StaticPositions data = testing::noise_free_positions(Coefficients::paper_preset(), flat);
  EXPECT_THROW(calibrate_turntable(data), InputError);
  data = testing::noise_free_positions();
  data.attitudes.reset();
  EXPECT_THROW(calibrate_turntable(data), InputError);
  data = testing::noise_free_positions();
  data.site.reset();
  EXPECT_THROW(calibrate_turntable(data), InputError);
  TurntableOptions o;
  o.site = Geodetic::from_degrees(45.7, 0.0);
  EXPECT_NO_THROW(calibrate_turntable(data, o));
  o.site = Geodetic::from_degrees(120.0, 0.0);
  EXPECT_THROW(calibrate_turntable(data, o), OptionError);
}

}  // namespace
}  // namespace fogcal::calib
