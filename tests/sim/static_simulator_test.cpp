#include "fogcal/sim/static_simulator.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/model/indicator.hpp"
#include "fogcal/noise/dwell_covariance.hpp"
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
  o.noise = GyroNoiseOptions::datasheet(0.01, 0.0);
  o.noise.sf_jitter_ppm = 0.0;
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
  o.noise = GyroNoiseOptions::datasheet(0.01, 0.0);
  o.noise.sf_jitter_ppm = 0.0;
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
  o.noise.axes[2].flicker = std::nan("");
  EXPECT_THROW(simulate_static(o), OptionError);
}

// Means mode draws the dwell means from the covariance model of noise/dwell_covariance.hpp:
// the spread of position 0 and the correlation of neighbouring dwells over many seeds match it
// (flicker bias instability only; 1000 seeds: a variance within ~9 % at 2 sigma).
TEST(StaticSimulator, MeansModeFollowsTheDwellCovarianceModel) {
  StaticSimOptions o;
  o.noise = GyroNoiseOptions::datasheet(0.0, 0.005);
  o.noise.sf_jitter_ppm = 0.0;
  o.dwell_s = 300.0;
  const int seeds = 1000;
  std::vector<noise::Interval> iv;
  for (int k = 0; k < 24; ++k) iv.push_back({300.0 * k, 300.0});
  const Eigen::MatrixXd c = noise::dwell_mean_covariance(o.noise.axes[0], iv, o.noise.flicker);
  double s00 = 0.0, s01 = 0.0, s11 = 0.0;
  for (int seed = 0; seed < seeds; ++seed) {
    o.seed = static_cast<std::uint64_t>(seed);
    const StaticSimResult r = simulate_static(o);
    double e[2];
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d w = compensate(o.truth, r.positions.N.row(k).transpose());
      e[k] = (w - earth_rate_body_dph((*r.positions.attitudes)[static_cast<std::size_t>(k)],
                                      o.site.lat_rad))
                 .x();
    }
    s00 += e[0] * e[0];
    s01 += e[0] * e[1];
    s11 += e[1] * e[1];
  }
  EXPECT_NEAR(s00 / seeds / c(0, 0), 1.0, 0.1);
  EXPECT_NEAR(s11 / seeds / c(1, 1), 1.0, 0.1);
  const double rho_model = c(0, 1) / std::sqrt(c(0, 0) * c(1, 1));
  const double rho = s01 / std::sqrt(s00 * s11);
  EXPECT_NEAR(rho, rho_model, 0.08) << rho_model;
  EXPECT_GT(rho_model, 0.5);  // flicker: neighbouring dwells are strongly correlated
}

}  // namespace
}  // namespace fogcal
