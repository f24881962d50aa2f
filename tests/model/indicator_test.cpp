#include "fogcal/model/indicator.hpp"

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/sim/attitudes.hpp"

namespace fogcal {
namespace {

StaticPositions noise_free(const Coefficients& c, const std::vector<Attitude>& atts, double lat) {
  StaticPositions p;
  p.N.resize(static_cast<Eigen::Index>(atts.size()), 3);
  for (std::size_t k = 0; k < atts.size(); ++k) {
    p.N.row(static_cast<Eigen::Index>(k)) =
        fog_output(c, earth_rate_body_dph(atts[k], lat)).transpose();
    p.dwell_s.push_back(300);
    p.labels.push_back(std::to_string(k));
  }
  return p;
}

TEST(Indicator, ZeroOnNoiseFreeDataAtTheTruth) {
  const Coefficients c = Coefficients::paper_preset();
  const StaticPositions p = noise_free(c, cube_attitudes_24(), 45.7);
  EXPECT_LT(indicator_sigma(c.data(), p.N), 1e-9);
  EXPECT_LT(indicator_rms(c.data(), p.N), 1e-9);
  EXPECT_LT(norm_residuals(c.data(), p.N).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Indicator, MatchesDirectDefinition) {
  const Coefficients truth = Coefficients::paper_preset();
  const StaticPositions p = noise_free(truth, cube_attitudes_24(), 30.0);
  Coefficients c = truth;
  c[Kgx] *= 1.0001;
  c[wyo] += 0.01;
  c[Egxz] += 1e-4;
  const Eigen::VectorXd d = norm_square_deviations(c.data(), p.N);
  const double mean = d.mean();
  const double sigma = std::sqrt((d.array() - mean).square().mean());
  const double rms = std::sqrt(d.array().square().mean());
  EXPECT_NEAR(indicator_sigma(c.data(), p.N), sigma, 1e-12 * (1 + sigma));
  EXPECT_NEAR(indicator_rms(c.data(), p.N), rms, 1e-12 * (1 + rms));
  EXPECT_NEAR(evaluate_indicator(IndicatorKind::rms, c.data(), p.N), rms, 1e-12);
  const Eigen::VectorXd r = norm_residuals(c.data(), p.N);
  for (int k = 0; k < p.size(); ++k) {
    const Eigen::Vector3d w = compensate(c, p.N.row(k).transpose());
    EXPECT_NEAR(r[k], w.norm() - wgs84::kEarthRateDph, 1e-12);
    EXPECT_NEAR(d[k], w.squaredNorm() - wgs84::kEarthRateDph * wgs84::kEarthRateDph, 1e-10);
  }
}

// algorithms.md §2 known defect: scaling K by l and w0 by 1/l divides sigma by l^2 exactly
// (the d_k scale by 1/l^2 plus a common offset, which sigma ignores) while rms does not fall.
TEST(Indicator, SigmaDefectScaleRunsOff) {
  const Coefficients truth = Coefficients::paper_preset();
  StaticPositions p = noise_free(truth, cube_attitudes_24(), 45.7);
  Coefficients c = truth;
  c[Kgx] *= 1.00002;  // a little off so that sigma > 0
  c[wzo] += 0.002;
  const double s1 = indicator_sigma(c.data(), p.N);
  const double r1 = indicator_rms(c.data(), p.N);
  Coefficients big = c;
  const double lambda = 2.0;
  for (int i = Kgx; i <= Kgz; ++i) big[i] *= lambda;
  for (int i = wxo; i <= wzo; ++i) big[i] /= lambda;
  const double s2 = indicator_sigma(big.data(), p.N);
  EXPECT_NEAR(s2, s1 / (lambda * lambda), 1e-9 * s1);
  EXPECT_GT(indicator_rms(big.data(), p.N), 100.0 * r1);
}

TEST(Indicator, ParseKinds) {
  EXPECT_EQ(parse_enum(kIndicatorNames, "sigma", "indicator"), IndicatorKind::sigma);
  EXPECT_EQ(parse_enum(kIndicatorNames, "rms", "indicator"), IndicatorKind::rms);
  EXPECT_THROW(parse_enum(kIndicatorNames, "mse", "indicator"), OptionError);
}

TEST(StaticPositions, QuadricRankDetectsUndeterminedSets) {
  const Coefficients c = Coefficients::paper_preset();
  EXPECT_EQ(noise_free(c, cube_attitudes_24(), 45.7).quadric_rank(), 9);
  EXPECT_NO_THROW(noise_free(c, cube_attitudes_24(), 45.7).check_determinable("x"));
  EXPECT_NO_THROW(noise_free(c, cube_attitudes_12(), 45.7).check_determinable("x"));
  // Eight distinct attitudes, each repeated three times: 24 rows but undetermined.
  std::vector<Attitude> dup;
  for (int rep = 0; rep < 3; ++rep) {
    for (int k = 0; k < 8; ++k) dup.push_back(cube_attitudes_24()[static_cast<std::size_t>(3 * k)]);
  }
  StaticPositions p = noise_free(c, dup, 45.7);
  EXPECT_LT(p.quadric_rank(), 9);
  EXPECT_THROW(p.check_determinable("dup.csv"), InputError);
  // Noise at the level of averaged outputs does not hide the degeneracy.
  for (int k = 0; k < p.size(); ++k) p.N(k, 0) += 1e-3 * std::sin(7.0 * k);
  EXPECT_LT(p.quadric_rank(), 9);
  // Only z-up headings: all on one circle.
  std::vector<Attitude> flat;
  for (int k = 0; k < 12; ++k) flat.push_back({0.0, 0.0, 30.0 * k});
  EXPECT_THROW(noise_free(c, flat, 45.7).check_determinable("flat"), InputError);
  const std::vector<Attitude> all = cube_attitudes_24();
  EXPECT_THROW(noise_free(c, std::vector<Attitude>(all.begin(), all.begin() + 8), 45.7)
                   .check_determinable("few"),
               InputError);
}

}  // namespace
}  // namespace fogcal
