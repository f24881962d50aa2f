#include "fogcal/noise/flicker.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/noise/noise_terms.hpp"

namespace fogcal::noise {
namespace {

// Max relative deviation of the summed Allan deviation from 0.664 B over [lo, hi].
double max_relative_error(const std::vector<GaussMarkovComponent>& c, double B, double lo,
                          double hi) {
  double worst = 0.0;
  for (double T = lo; T <= hi * 1.0000001; T *= std::pow(10.0, 1.0 / 40.0)) {
    const double adev = std::sqrt(gauss_markov_allan_variance(c, T));
    worst = std::max(worst, std::abs(adev / (std::sqrt(kFlickerAllanFactor) * B) - 1.0));
  }
  return worst;
}

TEST(GaussMarkovAllan, ClosedFormLimitsAndSeries) {
  const double s = 2.0, tau = 100.0;
  // T << tau: (2/3) sigma^2 T/tau; T >> tau: 2 sigma^2 tau/T.
  EXPECT_NEAR(gauss_markov_allan_variance(s, tau, 1e-3) / ((2.0 / 3.0) * 4.0 * 1e-5), 1.0, 1e-4);
  // Series to second order: sigma^2 ((2/3) x - x^2/2), x = 1e-5.
  EXPECT_NEAR(gauss_markov_allan_variance(s, tau, 1e-3), 4.0 * ((2.0 / 3.0) * 1e-5 - 0.5e-10),
              2e-15);
  EXPECT_NEAR(gauss_markov_allan_variance(s, tau, 1e7) / (2.0 * 4.0 * tau / 1e7), 1.0, 1e-4);
  // Series (x < 0.5) and closed form agree at the switch.
  const double below = gauss_markov_allan_variance(s, tau, 0.4999999 * tau);
  const double above = gauss_markov_allan_variance(s, tau, 0.5000001 * tau);
  EXPECT_NEAR(below / above, 1.0, 1e-6);
  // Direct closed form at T = 3 tau.
  const double x = 3.0;
  EXPECT_NEAR(gauss_markov_allan_variance(s, tau, 3.0 * tau),
              4.0 / (x * x) * (2 * x - 3 + 4 * std::exp(-x) - std::exp(-2 * x)), 1e-14);
  // Peak ~0.62 sigma near T ~ 1.9 tau (noise.md).
  double peak = 0.0, at = 0.0;
  for (double T = 0.1 * tau; T < 10 * tau; T *= 1.001) {
    const double a = std::sqrt(gauss_markov_allan_variance(s, tau, T));
    if (a > peak) peak = a, at = T;
  }
  EXPECT_NEAR(peak / s, 0.62, 0.01);
  EXPECT_NEAR(at / tau, 1.9, 0.1);
}

TEST(FlickerComponents, SumIsFlatAcrossTheBand) {
  const double B = 0.005;
  const FlickerBand band;  // 1 s .. 1e6 s, 2 per decade
  const auto c = flicker_components(B, band);
  ASSERT_GE(c.size(), 10u);
  EXPECT_LT(max_relative_error(c, B, 1.0, 1e6), 0.005);  // the whole band: 0.5 %
  // Outside the band it is not flicker any more: falls below the floor.
  EXPECT_LT(std::sqrt(gauss_markov_allan_variance(c, 0.01)), 0.3 * 0.664 * B);
  EXPECT_LT(std::sqrt(gauss_markov_allan_variance(c, 1e9)), 0.3 * 0.664 * B);
}

TEST(FlickerComponents, OtherBandsAndDensities) {
  for (int per_decade : {1, 2, 3, 5, 10}) {
    const FlickerBand band{0.1, 1e5, per_decade};
    const auto c = flicker_components(1.0, band);
    EXPECT_LT(max_relative_error(c, 1.0, 0.1, 1e5), 0.02) << per_decade;
  }
}

TEST(FlickerComponents, SingleGaussMarkovIsNotFlat) {
  // Guard against a broken sum: one GM component peaks and falls by > 3x within two decades.
  const std::vector<GaussMarkovComponent> one = {{1.0, 100.0}};
  const double peak = std::sqrt(gauss_markov_allan_variance(one, 190.0));
  EXPECT_LT(std::sqrt(gauss_markov_allan_variance(one, 19000.0)), peak / 3.0);
  EXPECT_LT(std::sqrt(gauss_markov_allan_variance(one, 1.9)), peak / 3.0);
  EXPECT_GT(max_relative_error(one, peak / 0.664, 1.0, 1e4), 0.5);
}

TEST(FlickerComponents, ScalesWithBAndValidates) {
  const auto a = flicker_components(1.0);
  const auto b = flicker_components(3.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_DOUBLE_EQ(b[i].sigma, 3.0 * a[i].sigma);
    EXPECT_DOUBLE_EQ(b[i].tau_s, a[i].tau_s);
  }
  EXPECT_TRUE(flicker_components(0.0).empty());
  EXPECT_THROW(flicker_components(1.0, {0.0, 1e5, 2}), OptionError);
  EXPECT_THROW(flicker_components(1.0, {1.0, 5.0, 2}), OptionError);
  EXPECT_THROW(flicker_components(1.0, {1.0, 1e5, 0}), OptionError);
  EXPECT_THROW(flicker_components(-1.0), OptionError);
  try {
    FlickerBand{1.0, 1e5, 11}.validate("noise.flicker");
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("noise.flicker.per_decade"), std::string::npos);
  }
}

}  // namespace
}  // namespace fogcal::noise
