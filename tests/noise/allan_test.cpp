#include "fogcal/noise/allan.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/noise/allan_confidence.hpp"
#include "fogcal/noise/noise_generator.hpp"

namespace fogcal::noise {
namespace {

std::vector<double> random_data(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> y(n);
  double walk = 0.0;
  for (auto& v : y) {
    walk += 0.01 * u(rng);
    v = 0.3 + u(rng) + walk;  // white + a little random walk + offset
  }
  return y;
}

TEST(AllanGrid, LogSpacedIntegersThenMultiplesOfPowersOfTwo) {
  AllanOptions o;
  const auto m = allan_cluster_sizes(1000000, o);
  ASSERT_GT(m.size(), 40u);
  EXPECT_EQ(m[0], 1);
  EXPECT_EQ(m[1], 2);
  EXPECT_LE(m.back(), (1000000 - 1) / 2);
  for (std::size_t i = 1; i < m.size(); ++i) {
    EXPECT_GT(m[i], m[i - 1]);
    if (m[i] >= 32) {
      // A multiple of 2^k with m/2^k in [16, 32].
      int k = 0;
      while (m[i] % (std::int64_t{2} << k) == 0 && (m[i] >> (k + 1)) >= 16) ++k;
      EXPECT_GE(m[i] >> k, 16);
      EXPECT_LE(m[i] >> k, 32);
    }
  }
  // >= 8 per decade above the integer-rounding region: decade [1000, 10000) holds >= 7.
  int in_decade = 0;
  for (auto v : m) in_decade += (v >= 1000 && v < 10000);
  EXPECT_GE(in_decade, 7);
  o.per_decade = 20;
  EXPECT_GT(allan_cluster_sizes(1000000, o).size(), 2 * m.size() - 10);
}

TEST(AllanDeviation, FullModeEqualsTheDefinition) {
  for (std::size_t n : {50u, 1001u, 9000u}) {
    const auto y = random_data(n, n);
    AllanOptions o;
    o.overlap = AllanOverlap::full;
    const AllanCurve c = allan_deviation(y, 0.01, o);
    ASSERT_GT(c.size(), 5u);
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double direct =
          std::sqrt(allan_variance_direct(y.data(), n, c.m[i], AllanKind::overlapping));
      EXPECT_NEAR(c.adev[i] / direct, 1.0, 1e-12) << "n " << n << " m " << c.m[i];
      EXPECT_EQ(c.stride[i], 1);
      EXPECT_DOUBLE_EQ(c.tau_s[i], 0.01 * c.m[i]);
    }
  }
}

TEST(AllanDeviation, FastModeIsExactAtSmallMAndTheStridedDefinitionAbove) {
  // Sizes chosen to exercise the streamed blocks: several level-0 and level-1 blocks, odd
  // lengths (dropped samples at each level), and a series shorter than one block.
  for (std::size_t n : {777u, 4097u, 20011u, 70001u}) {
    const auto y = random_data(n, 3 * n);
    const AllanCurve fast = allan_deviation(y, 1.0);
    int strided = 0;
    for (std::size_t i = 0; i < fast.size(); ++i) {
      const std::int64_t s = fast.stride[i];
      if (fast.m[i] < 32) {
        EXPECT_EQ(s, 1) << fast.m[i];
      }
      strided += s > 1;
      const double direct =
          std::sqrt(allan_variance_direct(y.data(), n, fast.m[i], AllanKind::overlapping, s));
      EXPECT_NEAR(fast.adev[i] / direct, 1.0, 1e-12) << "n " << n << " m " << fast.m[i];
    }
    if (n > 10000) {
      EXPECT_GT(strided, 10);
    }
  }
  // The direct reference computes the same strides.
  const auto y = random_data(3000, 9);
  const AllanCurve a = allan_deviation(y, 1.0), b = allan_deviation_direct(y.data(), 3000, 1.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a.adev[i] / b.adev[i], 1.0, 1e-12);
}

TEST(AllanDeviation, FastAndFullAgreeStatistically) {
  // On white noise the strided estimator scatters like the full one: within a few % where
  // there are many clusters.
  NoiseTerms t;
  t.white = 1.0;
  NoiseGenerator g(t, 1.0, 11);
  const auto y = g.generate(1 << 18);
  AllanOptions full;
  full.overlap = AllanOverlap::full;
  const AllanCurve a = allan_deviation(y, 1.0), b = allan_deviation(y, 1.0, full);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.m[i] > 2000) break;
    EXPECT_NEAR(a.adev[i] / b.adev[i], 1.0, 0.02) << a.m[i];
  }
}

TEST(AllanDeviation, ModifiedAndTotalEqualTheirDefinitions) {
  for (std::size_t n : {30u, 997u, 2500u}) {
    const auto y = random_data(n, n + 1);
    for (AllanKind kind : {AllanKind::modified, AllanKind::total}) {
      AllanOptions o;
      o.kind = kind;
      const AllanCurve c = allan_deviation(y, 0.5, o);
      const AllanCurve d = allan_deviation_direct(y.data(), n, 0.5, o);
      ASSERT_EQ(c.size(), d.size());
      ASSERT_GT(c.size(), 3u);
      for (std::size_t i = 0; i < c.size(); ++i) {
        EXPECT_NEAR(c.adev[i] / d.adev[i], 1.0, 1e-12)
            << to_string(kind) << " n " << n << " m " << c.m[i];
      }
      if (kind == AllanKind::modified) {
        EXPECT_LE(3 * c.m.back(), static_cast<std::int64_t>(n));
      }
    }
  }
  // At m = 1 the modified variance is the Allan variance.
  const auto y = random_data(500, 5);
  EXPECT_NEAR(allan_variance_direct(y.data(), 500, 1, AllanKind::modified) /
                  allan_variance_direct(y.data(), 500, 1, AllanKind::overlapping),
              1.0, 1e-12);
}

TEST(AllanDeviation, WhiteNoiseRecoveredAtShortTau) {
  NoiseTerms t;
  t.white = 0.03;  // (deg/h) sqrt(s): ARW 0.0005 deg/sqrt(h)
  NoiseGenerator g(t, 0.01, 2024);
  const auto y = g.generate(1 << 19);
  for (AllanKind kind : {AllanKind::overlapping, AllanKind::total}) {
    AllanOptions o;
    o.kind = kind;
    const AllanCurve c = allan_deviation(y, 0.01, o);
    for (std::size_t i = 0; i < c.size() && c.m[i] <= 1000; ++i) {
      EXPECT_NEAR(c.adev[i] * std::sqrt(c.tau_s[i]) / 0.03, 1.0, 0.03) << c.m[i];
      EXPECT_EQ(c.alpha[i], 0) << c.m[i];  // slope -1/2 identified as white FM
      EXPECT_LT(c.ci_low[i], c.adev[i]);
      EXPECT_GT(c.ci_high[i], c.adev[i]);
    }
  }
  // Modified: for white FM Mod sigma^2 = N^2/(2 tau) at large m (SP 1065 ratio 0.5).
  AllanOptions mo;
  mo.kind = AllanKind::modified;
  const AllanCurve c = allan_deviation(y, 0.01, mo);
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.m[i] >= 50 && c.m[i] <= 2000) {
      EXPECT_NEAR(c.adev[i] * std::sqrt(2.0 * c.tau_s[i]) / 0.03, 1.0, 0.05) << c.m[i];
    }
  }
}

TEST(AllanDeviation, InvalidInput) {
  std::vector<double> y = {1, 2, 3, 4};
  EXPECT_THROW(allan_deviation(y.data(), 2, 1.0), InputError);
  EXPECT_THROW(allan_deviation(y, 0.0), OptionError);
  y[2] = std::nan("");
  EXPECT_THROW(allan_deviation(y, 1.0), InputError);
  AllanOptions o;
  o.per_decade = 5;
  try {
    allan_deviation({1, 2, 3, 4}, 1.0, o);
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("allan.per_decade"), std::string::npos);
  }
  o.per_decade = 8;
  o.cluster_sizes = {4, 2};
  EXPECT_THROW(o.validate(), OptionError);
}

TEST(AllanConfidence, EdfFormulasAgainstHandValues) {
  // N = 1025 phase points (1024 rates), m = 4, by hand from SP 1065 Table 5:
  // WPM (1026)(1017)/(2*1021) = 510.98531
  EXPECT_NEAR(edf_overlapping_allan(1025, 4, 2), 1026.0 * 1017.0 / 2042.0, 1e-9);
  // WFM (3*1024/8 - 2*1023/1025) * 64/69 = (384 - 1.996098) * 0.9275362 = 354.3225
  EXPECT_NEAR(edf_overlapping_allan(1025, 4, 0), 354.32246, 1e-4);
  // FFM m >= 2: 5*1025^2 / (16 (1025 + 12)) = 316.6847
  EXPECT_NEAR(edf_overlapping_allan(1025, 4, -1), 5.0 * 1025 * 1025 / (16.0 * 1037), 1e-9);
  // FFM m = 1: 2 (1023)^2 / (2.3*1025 - 4.9) = 889.4106
  EXPECT_NEAR(edf_overlapping_allan(1025, 1, -1), 2.0 * 1023 * 1023 / (2.3 * 1025 - 4.9), 1e-9);
  // RWFM (1023)/(4 * 1022^2) (1024^2 - 12*1024 + 64) = 253.0049
  EXPECT_NEAR(edf_overlapping_allan(1025, 4, -2),
              1023.0 / (4.0 * 1022 * 1022) * (1024.0 * 1024 - 12 * 1024 + 64), 1e-9);
  // FPM exp(sqrt(ln(1024/8) ln(9*1024/4)))
  EXPECT_NEAR(edf_overlapping_allan(1025, 4, 1),
              std::exp(std::sqrt(std::log(128.0) * std::log(2304.0))), 1e-9);
  // Total, Table 7: 1.17 * 1025/4 - 0.22
  EXPECT_NEAR(edf_total_variance(1025, 4, -1), 299.5925, 1e-9);
  EXPECT_NEAR(edf_total_variance(1025, 4, 0), 384.375, 1e-9);
  EXPECT_NEAR(edf_total_variance(1025, 4, -2), 0.93 * 1025 / 4 - 0.36, 1e-9);
  // Slopes to noise types.
  EXPECT_EQ(noise_alpha_from_slope(-1.0), 2);
  EXPECT_EQ(noise_alpha_from_slope(-0.5), 0);
  EXPECT_EQ(noise_alpha_from_slope(0.05), -1);
  EXPECT_EQ(noise_alpha_from_slope(0.5), -2);
  EXPECT_EQ(noise_alpha_from_slope(1.0), -2);
}

TEST(AllanConfidence, ChiSquareQuantilesAndInterval) {
  // Tabulated quantiles (Abramowitz & Stegun Table 26.8).
  EXPECT_NEAR(chi_square_quantile(0.975, 10), 20.4832, 1e-4);
  EXPECT_NEAR(chi_square_quantile(0.025, 10), 3.24697, 1e-5);
  EXPECT_NEAR(chi_square_quantile(0.5, 1), 0.454936, 1e-6);
  EXPECT_NEAR(chi_square_quantile(0.95, 100), 124.342, 1e-3);
  EXPECT_NEAR(chi_square_quantile(0.01, 2), -2.0 * std::log(0.99), 1e-12);  // exponential
  // Check of the quantile: P(nu/2, x/2) returns q.
  for (double nu : {0.7, 3.0, 47.5, 2000.0, 90000.0}) {
    for (double q : {0.001, 0.1587, 0.5, 0.8413, 0.999}) {
      const double x = chi_square_quantile(q, nu);
      EXPECT_NEAR(regularized_gamma_p(0.5 * nu, 0.5 * x), q, 1e-10) << nu << " " << q;
    }
  }
  // Wilson-Hilferty beyond nu = 1e5 agrees with the exact inversion at 1e5.
  const double exact = chi_square_quantile(0.1587, 99999.0);
  const double wh = chi_square_quantile(0.1587, 100001.0);
  EXPECT_NEAR(wh / exact, 1.0 + 2.0 / 99999.0 * 0.99, 1e-6);
  // Interval: sigma sqrt(nu / chi2_{(1+p)/2}), sigma sqrt(nu / chi2_{(1-p)/2}).
  const auto [lo, hi] = chi_square_interval(2.0, 10.0, 0.95);
  EXPECT_NEAR(lo, 2.0 * std::sqrt(10.0 / 20.4832), 1e-4);
  EXPECT_NEAR(hi, 2.0 * std::sqrt(10.0 / 3.24697), 1e-4);
}

}  // namespace
}  // namespace fogcal::noise
