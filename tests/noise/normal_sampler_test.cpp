#include "fogcal/noise/normal_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace fogcal::noise {
namespace {

TEST(NormalSampler, MomentsTailsAndKolmogorovSmirnov) {
  const std::size_t n = 1 << 21;
  std::vector<double> z(n);
  NormalSampler normal(2024);
  normal.fill(z.data(), n);
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  std::size_t beyond3 = 0, beyond_r = 0;
  for (double v : z) {
    m1 += v;
    m2 += v * v;
    m3 += v * v * v;
    m4 += v * v * v * v;
    beyond3 += std::abs(v) > 3.0;
    beyond_r += std::abs(v) > 3.6541528853610088;  // the tail algorithm's region
  }
  const double dn = static_cast<double>(n);
  m1 /= dn, m2 /= dn, m3 /= dn, m4 /= dn;
  // 5-sigma bounds for n = 2^21: mean 1/sqrt(n), var sqrt(2/n), skew sqrt(15/n), kurt sqrt(96/n).
  EXPECT_NEAR(m1, 0.0, 5.0 / std::sqrt(dn));
  EXPECT_NEAR(m2, 1.0, 5.0 * std::sqrt(2.0 / dn));
  EXPECT_NEAR(m3, 0.0, 5.0 * std::sqrt(15.0 / dn));
  EXPECT_NEAR(m4, 3.0, 5.0 * std::sqrt(96.0 / dn));
  // P(|z| > 3) = 2.6998e-3, P(|z| > r) = 2.5802e-4: binomial 5-sigma.
  const double p3 = 2.6998e-3, pr = 2.5802e-4;
  EXPECT_NEAR(beyond3 / dn, p3, 5.0 * std::sqrt(p3 / dn));
  EXPECT_NEAR(beyond_r / dn, pr, 5.0 * std::sqrt(pr / dn));
  // KS distance against Phi: the 0.1 % critical value is 1.95/sqrt(n).
  std::sort(z.begin(), z.end());
  double d = 0.0;
  for (std::size_t i = 0; i < n; i += 7) {
    const double F = 0.5 * std::erfc(-z[i] / std::sqrt(2.0));
    d = std::max({d, std::abs(F - i / dn), std::abs(F - (i + 1) / dn)});
  }
  EXPECT_LT(d, 1.95 / std::sqrt(dn));
}

TEST(NormalSampler, DeterministicAndSeedDependent) {
  NormalSampler a(5), b(5), c(6);
  for (int i = 0; i < 1000; ++i) {
    const double x = a();
    EXPECT_EQ(x, b());
    if (i == 0) {
      EXPECT_NE(x, c());
    }
  }
}

}  // namespace
}  // namespace fogcal::noise
