#include "fogcal/sim/static_simulator.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/model/indicator.hpp"
#include "fogcal/sim/attitudes.hpp"

namespace fogcal {
namespace {

TEST(StaticSimulator, NoiseFreeMeansAreTheModel) {
  StaticSimOptions o;
  o.noise = GyroNoiseOptions::none();
  const StaticSimResult r = simulate_static(o);
  ASSERT_EQ(r.positions.size(), 24);
  ASSERT_TRUE(r.positions.attitudes.has_value());
  EXPECT_LT(indicator_rms(o.truth.data(), r.positions.N), 1e-9);
  EXPECT_EQ(r.positions.labels.front(), "P01");
}

TEST(StaticSimulator, SameSeedSameDataOtherSeedOtherData) {
  StaticSimOptions o;
  o.seed = 11;
  const auto a = simulate_static(o).positions.N;
  const auto b = simulate_static(o).positions.N;
  EXPECT_EQ(a, b);
  o.seed = 12;
  EXPECT_NE(a, simulate_static(o).positions.N);
}

// Position means scatter as ARW/sqrt(T): with only white noise, the compensated mean rate's
// error per axis has standard deviation 60*arw/sqrt(T) deg/h. Over 200 seeds x 24 positions x
// 3 axes = 14400 draws the sample std is within ~1.2 % (3 sigma) of the truth.
TEST(StaticSimulator, MeansScatterAsArwOverRootT) {
  StaticSimOptions o;
  o.noise = GyroNoiseOptions::none();
  o.noise.arw_deg_rth = 0.01;
  o.dwell_s = 100.0;
  const double expected = 60.0 * 0.01 / std::sqrt(100.0);
  double s2 = 0.0;
  int n = 0;
  for (int seed = 0; seed < 200; ++seed) {
    o.seed = static_cast<std::uint64_t>(seed);
    const StaticSimResult r = simulate_static(o);
    for (int k = 0; k < r.positions.size(); ++k) {
      const Eigen::Vector3d w = compensate(o.truth, r.positions.N.row(k).transpose());
      const Eigen::Vector3d e =
          w - earth_rate_body_dph((*r.positions.attitudes)[static_cast<std::size_t>(k)],
                                  o.site.lat_rad);
      s2 += e.squaredNorm();
      n += 3;
    }
  }
  const double measured = std::sqrt(s2 / n);
  EXPECT_NEAR(measured / expected, 1.0, 0.025);
}

TEST(StaticSimulator, SamplesModeMeansAgreeWithArw) {
  StaticSimOptions o;
  o.noise = GyroNoiseOptions::none();
  o.noise.arw_deg_rth = 0.01;
  o.dwell_s = 20.0;
  o.rate_hz = 50.0;
  o.samples = true;
  const StaticSimResult r = simulate_static(o);
  ASSERT_TRUE(r.samples.has_value());
  EXPECT_EQ(r.samples->size(), 24u * 1000u);
  ASSERT_EQ(r.positions.size(), 24);
  double s2 = 0.0;
  for (int k = 0; k < 24; ++k) {
    const Eigen::Vector3d w = compensate(o.truth, r.positions.N.row(k).transpose());
    s2 += (w - earth_rate_body_dph((*r.positions.attitudes)[static_cast<std::size_t>(k)],
                                   o.site.lat_rad))
              .squaredNorm();
  }
  const double expected = 60.0 * 0.01 / std::sqrt(20.0);
  const double measured = std::sqrt(s2 / 72.0);
  EXPECT_GT(measured, 0.6 * expected);  // 72 draws: +-25 % at 3 sigma
  EXPECT_LT(measured, 1.4 * expected);
}

TEST(StaticSimulator, InvalidOptionsNameTheField) {
  StaticSimOptions o;
  o.dwell_s = -1;
  try {
    simulate_static(o);
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("dwell_s"), std::string::npos);
  }
  o = StaticSimOptions{};
  o.site = Geodetic::from_degrees(95.0, 0.0);
  EXPECT_THROW(simulate_static(o), OptionError);
  o = StaticSimOptions{};
  o.noise.arw_deg_rth = std::nan("");
  EXPECT_THROW(simulate_static(o), OptionError);
}

}  // namespace
}  // namespace fogcal
