#include "fogcal/calib/cramer_rao.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "calib_test_util.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/noise/datasheet.hpp"

namespace fogcal::calib {
namespace {

TEST(CramerRao, WhiteNoiseBoundScalesWithTheNoise) {
  const StaticPositions data = testing::noise_free_positions();
  GyroNoiseOptions m = GyroNoiseOptions::datasheet(0.0005, 0.0);
  m.sf_jitter_ppm = 0.0;
  const CramerRaoBound b1 = cramer_rao_bound(data, Coefficients::paper_preset(), m);
  m = GyroNoiseOptions::datasheet(0.001, 0.0);
  m.sf_jitter_ppm = 0.0;
  const CramerRaoBound b2 = cramer_rao_bound(data, Coefficients::paper_preset(), m);
  for (int i = 0; i < kNumObservable; ++i) {
    EXPECT_GT(b1.std_observable[i], 0.0);
    EXPECT_NEAR(b2.std_observable[i] / b1.std_observable[i], 2.0, 1e-9);
  }
  EXPECT_DOUBLE_EQ(b1.std_coefficients[Egxy], 0.5 * b1.std_observable[6]);
}

TEST(CramerRao, FlickerDoesNotAverageAway) {
  // White noise alone: the bound falls as 1/sqrt(T). With flicker bias instability it levels
  // off: the 10 h bound is not far below the 300 s one (noise.md "Checks worth having").
  auto bound_wxo = [](double dwell, double bias) {
    StaticSimOptions clean;
    clean.noise = GyroNoiseOptions::none();
    clean.dwell_s = dwell;
    const StaticPositions data = simulate_static(clean).positions;
    GyroNoiseOptions m = GyroNoiseOptions::datasheet(0.0005, bias);
    m.sf_jitter_ppm = 0.0;
    return cramer_rao_bound(data, clean.truth, m).std_coefficients[wxo];
  };
  EXPECT_NEAR(bound_wxo(300.0, 0.0) / bound_wxo(36000.0, 0.0), std::sqrt(120.0), 0.05);
  const double ratio = bound_wxo(300.0, 0.005) / bound_wxo(36000.0, 0.005);
  EXPECT_LT(ratio, 3.0) << ratio;
  // ... while a single Gauss-Markov bias of 100 s (fogcal 0.1's model) does average away.
  auto bound_gm = [](double dwell) {
    StaticSimOptions clean;
    clean.noise = GyroNoiseOptions::none();
    clean.dwell_s = dwell;
    const StaticPositions data = simulate_static(clean).positions;
    GyroNoiseOptions m = GyroNoiseOptions::datasheet(0.0005, 0.005, BiasModel::gauss_markov, 100.0);
    m.sf_jitter_ppm = 0.0;
    return cramer_rao_bound(data, clean.truth, m).std_coefficients[wxo];
  };
  EXPECT_GT(bound_gm(300.0) / bound_gm(36000.0), 5.0);
}

TEST(CramerRao, DegenerateAttitudesAndZeroNoiseRefused) {
  const StaticPositions flat = testing::noise_free_positions(
      Coefficients::paper_preset(), std::vector<Attitude>(24, Attitude{0.0, 90.0, 0.0}));
  EXPECT_THROW(cramer_rao_bound(flat, Coefficients::paper_preset(), GyroNoiseOptions{}),
               InputError);
  const StaticPositions data = testing::noise_free_positions();
  EXPECT_THROW(cramer_rao_bound(data, Coefficients::paper_preset(), GyroNoiseOptions::none()),
               InputError);
}

}  // namespace
}  // namespace fogcal::calib
