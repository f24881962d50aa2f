#include "fogcal/noise/noise_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "../test_env.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/noise/allan.hpp"
#include "fogcal/noise/dwell_covariance.hpp"

namespace fogcal::noise {
namespace {

using fogcal::testing::sanitized;

double interval_mean(const std::vector<double>& y, double dt, const Interval& iv) {
  const auto a = static_cast<std::size_t>(std::llround(iv.start_s / dt));
  const auto b = static_cast<std::size_t>(std::llround((iv.start_s + iv.duration_s) / dt));
  double s = 0.0;
  for (std::size_t i = a; i < b; ++i) s += y[i];
  return s / static_cast<double>(b - a);
}

TEST(NoiseGenerator, DwellMeanSpreadMatchesTheCovarianceModel) {
  // Every generated term at once, dt = 1 s: white, flicker (exact per-sample components
  // tau < 100 s and multi-rate ones above), the legacy GM (tau 50 s: exact path), random walk
  // and ramp. Dwells: 300 s, an adjacent 300 s, 1 h, and an adjacent 10 h.
  NoiseTerms t;
  t.white = 1.0;
  t.flicker = 0.05;
  t.gauss_markov = {0.05, 50.0};
  t.random_walk = 2e-4;
  t.ramp = 1e-6;
  const double dt = 1.0;
  const std::vector<Interval> dwells = {{0, 300}, {300, 300}, {3600, 3600}, {7200, 36000}};
  const Eigen::MatrixXd C = dwell_mean_covariance(t, dwells);
  // S seeds: the sample variance of S zero-mean values scatters by sqrt(2/S) (Gaussian; the
  // random-sign ramp scatters less); a sample correlation by (1 - rho^2)/sqrt(S). 4 sigma.
  const int S = sanitized() ? 150 : 1000;
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(4, 4);
  for (int s = 0; s < S; ++s) {
    NoiseGenerator g(t, dt, derive_seed(77, static_cast<std::uint64_t>(s)));
    const auto y = g.generate(43200);
    Eigen::Vector4d m;
    for (int i = 0; i < 4; ++i) m(i) = interval_mean(y, dt, dwells[static_cast<std::size_t>(i)]);
    sum += m * m.transpose();
  }
  const Eigen::MatrixXd E = sum / S;  // the means are 0: no centring
  const double tol_var = 4.0 * std::sqrt(2.0 / S);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(E(i, i) / C(i, i), 1.0, tol_var) << "dwell " << i;
  }
  for (auto [i, j] : {std::pair{0, 1}, std::pair{2, 3}, std::pair{0, 3}}) {
    const double r = C(i, j) / std::sqrt(C(i, i) * C(j, j));
    const double rs = E(i, j) / std::sqrt(E(i, i) * E(j, j));
    EXPECT_NEAR(rs, r, 4.0 * (1.0 - r * r) / std::sqrt(S) + 0.01) << i << "," << j;
  }
}

TEST(NoiseGenerator, FlickerAllanDeviationIsFlat) {
  // Flicker only, B = 1: the Allan deviation of a long log stays within 20 % of 0.664 B over
  // two decades (noise.md), here checked over three, at two sample rates (1 Hz: mostly exact
  // components; 100 Hz: the multi-rate interpolation of every component above 2 s).
  NoiseTerms t;
  t.flicker = 1.0;
  struct Case {
    double dt;
    std::size_t n;
    double lo, hi;
  };
  const std::size_t big = sanitized() ? (1u << 18) : (1u << 20);
  for (const Case c : {Case{1.0, big, 10.0, 1e4}, Case{0.01, 2 * big, 1.0, 1000.0}}) {
    NoiseGenerator g(t, c.dt, 5);
    const auto y = g.generate(c.n);
    const AllanCurve a = allan_deviation(y, c.dt);
    int checked = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      // At least 20 cluster lengths in the log (the sanitized runs are shorter).
      const double hi = std::min(c.hi, static_cast<double>(c.n) * c.dt / 20.0);
      if (a.tau_s[i] < c.lo || a.tau_s[i] > hi) continue;
      EXPECT_NEAR(a.adev[i] / 0.6643, 1.0, 0.20) << "dt " << c.dt << " tau " << a.tau_s[i];
      ++checked;
    }
    EXPECT_GE(checked, 16);
  }
  // A single GM is not flat: it falls by > 3x two decades past its peak.
  NoiseTerms gm;
  gm.gauss_markov = {1.0, 10.0};
  NoiseGenerator g(gm, 1.0, 5);
  const auto y = g.generate(1 << 18);
  const AllanCurve a = allan_deviation(y, 1.0);
  // The points nearest 20 s (peak ~1.9 tau) and 2000 s.
  double at20 = 0, at2000 = 0, d20 = 1e9, d2000 = 1e9;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double l = std::log(a.tau_s[i]);
    if (std::abs(l - std::log(20.0)) < d20) d20 = std::abs(l - std::log(20.0)), at20 = a.adev[i];
    if (std::abs(l - std::log(2000.0)) < d2000) {
      d2000 = std::abs(l - std::log(2000.0)), at2000 = a.adev[i];
    }
  }
  ASSERT_GT(at20, 0.0);
  EXPECT_LT(at2000, at20 / 3.0);
}

TEST(NoiseGenerator, ShortTauOfEveryTermMatchesTheModel) {
  // The 100 Hz Allan deviation of white + random walk + ramp against eq. C.1 (fast mode).
  NoiseTerms t;
  t.white = 0.5;
  t.random_walk = 0.05;
  t.ramp = 1e-4;
  NoiseGenerator g(t, 0.01, 9);
  const auto y = g.generate(sanitized() ? (1u << 18) : (1u << 21));
  const AllanCurve a = allan_deviation(y, 0.01);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.edf[i] < 200) continue;  // 5 sigma of a chi-square with 200 dof: 25 % in variance
    const double model = std::sqrt(allan_variance(t, a.tau_s[i]));
    EXPECT_NEAR(a.adev[i] / model, 1.0, 2.5 / std::sqrt(a.edf[i]) + 0.005) << a.tau_s[i];
  }
}

TEST(NoiseGenerator, DeterministicForASeedInAnyChunking) {
  NoiseTerms t;
  t.white = 0.03;
  t.flicker = 0.005;
  t.random_walk = 1e-4;
  t.ramp = 1e-7;
  t.gauss_markov = {0.01, 0.5};
  NoiseGenerator a(t, 0.01, 123), b(t, 0.01, 123), c(t, 0.01, 124);
  std::vector<double> ya(10000);
  a.fill(ya.data(), 3);
  a.fill(ya.data() + 3, 5000);
  for (std::size_t i = 5003; i < 10000; ++i) ya[i] = a.next();
  bool differs = false;
  for (std::size_t i = 0; i < ya.size(); ++i) {
    const double vb = b.next();
    ASSERT_EQ(ya[i], vb) << i;
    differs |= c.next() != vb;
  }
  EXPECT_TRUE(differs);
  EXPECT_THROW(NoiseGenerator(t, 0.0, 1), OptionError);
  NoiseTerms bad;
  bad.white = -1;
  EXPECT_THROW(NoiseGenerator(bad, 0.01, 1), OptionError);
}

}  // namespace
}  // namespace fogcal::noise
