// The units checks of calib/recalibration.hpp that `calibrate` shares: a forgotten gyro unit
// (physical rates read as raw counts) is recognised from the scale factor the data imply.
#include "fogcal/calib/recalibration.hpp"

#include <string>

#include <gtest/gtest.h>

#include "fogcal/geo/units.hpp"

namespace fogcal::calib {
namespace {

TEST(PhysicalRatesAsCounts, NamesTheUnitWhoseScaleFactorTheDataImply) {
  // deg/s read as counts: K = 1/3600 counts per deg/h; 0.9 % off still matches, 1.1 % not.
  const auto dps = physical_rates_as_counts(1.0 / 3600.0 * 1.009);
  ASSERT_TRUE(dps.has_value());
  EXPECT_NE(dps->find("give --gyro-unit deg/s"), std::string::npos) << *dps;
  EXPECT_NE(dps->find("K = 0.000280278"), std::string::npos) << *dps;
  EXPECT_FALSE(physical_rates_as_counts(1.0 / 3600.0 * 1.011).has_value());
  // rad/s: K = pi / (180 * 3600) = 4.848e-6.
  const auto rad = physical_rates_as_counts(units::kDph * 0.995);
  ASSERT_TRUE(rad.has_value());
  EXPECT_NE(rad->find("give --gyro-unit rad/s"), std::string::npos) << *rad;
  // deg/h: K = 1.
  const auto dph = physical_rates_as_counts(1.004);
  ASSERT_TRUE(dph.has_value());
  EXPECT_NE(dph->find("give --gyro-unit deg/h"), std::string::npos) << *dph;
  // A real FOG's raw outputs (hundreds of counts per deg/h) and values between the units.
  for (const double k : {644.85, 0.5, 1e-3, 1e-5, 2.0}) {
    EXPECT_FALSE(physical_rates_as_counts(k).has_value()) << k;
  }
}

}  // namespace
}  // namespace fogcal::calib
