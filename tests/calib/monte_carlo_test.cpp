// The Monte Carlo driver: determinism whatever the thread count, statistics against hand
// computation, the bootstrap over positions, bad options.
#include "fogcal/calib/monte_carlo.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "calib_test_util.hpp"
#include "fogcal/calib/estimator.hpp"
#include "fogcal/core/error.hpp"

namespace fogcal::calib {
namespace {

TEST(MonteCarlo, ThreadCountDoesNotChangeResults) {
  MonteCarloSource src;
  src.scenario = StaticSimOptions{};
  EstimatorSettings st;
  st.three_phase.max_cycles = 1;
  const Estimator est = make_estimator("nafsa", Coefficients::paper_preset(), st);
  MonteCarloOptions mo;
  mo.runs = testing::sanitized() ? 3 : 6;
  mo.seed = 7;
  mo.threads = 1;
  const MonteCarloResult one = run_monte_carlo(src, est, mo);
  mo.threads = 2;
  int calls = 0;
  const MonteCarloResult two = run_monte_carlo(src, est, mo, [&](int done, int total) {
    ++calls;
    EXPECT_LE(done, total);
  });
  EXPECT_EQ(calls, mo.runs);
  ASSERT_EQ(one.runs.size(), two.runs.size());
  for (std::size_t r = 0; r < one.runs.size(); ++r) {
    EXPECT_EQ(one.runs[r].estimate, two.runs[r].estimate) << r;
  }
  for (std::size_t i = 0; i < kNumCoefficients; ++i)
    EXPECT_EQ(one.stats.mean[i], two.stats.mean[i]);
  // Fresh noise per run: the runs differ.
  EXPECT_NE(one.runs[0].estimate, one.runs[1].estimate);
}

TEST(MonteCarlo, StatsAgainstHandComputedValues) {
  Coefficients a = Coefficients::paper_preset(), b = a;
  b[Kgx] += 2.0;
  const CoefficientStats s = coefficient_stats({a, b}, Coefficients::paper_preset());
  EXPECT_DOUBLE_EQ(s.mean[Kgx], a[Kgx] + 1.0);
  EXPECT_NEAR(s.std[Kgx], std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.rmse[Kgx], std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.relative_error[Kgx], 1.0 / a[Kgx], 1e-15);
  EXPECT_EQ(s.std[wxo], 0.0);
}

TEST(MonteCarlo, BootstrapOverPositions) {
  MonteCarloSource src;
  src.data = testing::noise_free_positions();
  src.bootstrap = true;
  const StaticPositions d0 = monte_carlo_data(src, 3, 0);
  const StaticPositions d1 = monte_carlo_data(src, 3, 1);
  EXPECT_EQ(d0.size(), 24);
  EXPECT_NE(d0.labels, d1.labels);
  EXPECT_EQ(monte_carlo_data(src, 3, 0).labels, d0.labels);
  src.bootstrap = false;
  EXPECT_EQ(monte_carlo_data(src, 3, 5).labels, src.data->labels);
}

TEST(MonteCarlo, BadInputs) {
  MonteCarloSource src;
  const Estimator est = [](const StaticPositions&, std::uint64_t) { return RunOutput{}; };
  MonteCarloOptions mo;
  EXPECT_THROW(run_monte_carlo(src, est, mo), OptionError);
  src.data = testing::noise_free_positions();
  mo.runs = 0;
  EXPECT_THROW(run_monte_carlo(src, est, mo), OptionError);
  mo.runs = 2;
  mo.threads = -1;
  EXPECT_THROW(run_monte_carlo(src, est, mo), OptionError);
}

}  // namespace
}  // namespace fogcal::calib
