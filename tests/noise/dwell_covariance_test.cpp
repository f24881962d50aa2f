#include "fogcal/noise/dwell_covariance.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "fogcal/core/error.hpp"
#include "fogcal/noise/dwell_sampler.hpp"

namespace fogcal::noise {
namespace {

// Mixed lengths, unequal gaps, not in time order; intervals[3] touches intervals[1].
const std::vector<Interval> kIntervals = {
    {10.0, 300.0}, {2000.0, 60.0}, {400.0, 1500.0}, {2060.0, 3600.0}, {9000.0, 36000.0}};

// (1/(T1 T2)) int_I int_J k(s - t) dt ds = (1/(T1 T2)) int k(u) |I ∩ (J + u)| du, by composite
// Simpson on the overlap length, which is piecewise linear: split at its kinks, and at
// +-scale 2^j around u = 0 so that a kernel decaying on `scale` is resolved.
double brute_force(const std::function<double(double)>& k, const Interval& I, const Interval& J,
                   double scale) {
  const double a1 = I.start_s, b1 = I.start_s + I.duration_s;
  const double a2 = J.start_s, b2 = J.start_s + J.duration_s;
  auto overlap = [&](double u) {
    return std::max(0.0, std::min(b1, b2 + u) - std::max(a1, a2 + u));
  };
  const double lo_all = a1 - b2, hi_all = b1 - a2;
  std::vector<double> knots = {lo_all, a1 - a2, b1 - b2, hi_all, 0.0};
  for (int j = -6; j < 60; ++j) {
    knots.push_back(scale * std::ldexp(1.0, j));
    knots.push_back(-scale * std::ldexp(1.0, j));
  }
  std::sort(knots.begin(), knots.end());
  double total = 0.0;
  for (std::size_t s = 0; s + 1 < knots.size(); ++s) {
    const double lo = std::max(knots[s], lo_all), hi = std::min(knots[s + 1], hi_all);
    if (hi <= lo) continue;
    const int n = 200;
    const double h = (hi - lo) / n;
    double acc = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double u = lo + i * h;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      acc += w * k(u) * overlap(u);
    }
    total += acc * h / 3.0;
  }
  return total / (I.duration_s * J.duration_s);
}

// Brute-force double integral of min(s, t) (Wiener process), midpoint rule on a 1000^2 grid.
double brute_force_min(const Interval& I, const Interval& J) {
  const int n = 1000;
  const double h1 = I.duration_s / n, h2 = J.duration_s / n;
  double acc = 0.0;
  for (int i = 0; i < n; ++i) {
    const double s = I.start_s + (i + 0.5) * h1;
    for (int j = 0; j < n; ++j) acc += std::min(s, J.start_s + (j + 0.5) * h2);
  }
  return acc / (static_cast<double>(n) * n);
}

TEST(DwellCovariance, GaussMarkovAgainstBruteForce) {
  for (double tau : {5.0, 300.0, 1e4, 1e6}) {
    const double sigma = 0.7;
    auto k = [&](double u) { return sigma * sigma * std::exp(-std::abs(u) / tau); };
    for (const auto& I : kIntervals) {
      for (const auto& J : kIntervals) {
        const double exact = gauss_markov_dwell_covariance(sigma, tau, I, J);
        const double brute = brute_force(k, I, J, tau);
        EXPECT_NEAR(exact, brute, 1e-8 * std::abs(brute) + 1e-15)
            << "tau " << tau << " I " << I.start_s << " J " << J.start_s;
      }
    }
  }
}

TEST(DwellCovariance, EqualLengthFormulaOfNoiseMd) {
  // noise.md: Cov = sigma^2 (tau/T)^2 (1 - e^{-T/tau})^2 e^{-(D - T)/tau}, starts D apart.
  const double s = 1.3, tau = 200.0, T = 300.0, D = 450.0;
  const double expect =
      s * s * std::pow(tau / T * (1 - std::exp(-T / tau)), 2) * std::exp(-(D - T) / tau);
  EXPECT_NEAR(gauss_markov_dwell_covariance(s, tau, {0, T}, {D, T}), expect, 1e-15);
  // Var = (2 sigma^2 tau/T)[1 - (tau/T)(1 - e^{-T/tau})], and its limits.
  EXPECT_NEAR(gauss_markov_dwell_covariance(s, tau, {0, T}, {0, T}),
              2 * s * s * tau / T * (1 - tau / T * (1 - std::exp(-T / tau))), 1e-14);
  EXPECT_NEAR(gauss_markov_dwell_covariance(s, 1e9, {0, 1.0}, {0, 1.0}), s * s, 1e-8);
}

TEST(DwellCovariance, WholeMatrixAgainstBruteForceTermByTerm) {
  NoiseTerms t;
  t.white = 0.3;
  t.flicker = 0.02;
  t.random_walk = 1e-3;
  t.ramp = 2e-6;
  t.quantisation = 0.5;
  t.gauss_markov = {0.05, 120.0};
  const FlickerBand band;
  const Eigen::MatrixXd C = dwell_mean_covariance(t, kIntervals, band);
  auto comps = flicker_components(t.flicker, band);
  comps.push_back({t.gauss_markov.sigma, t.gauss_markov.tau_s});
  for (std::size_t i = 0; i < kIntervals.size(); ++i) {
    for (std::size_t j = 0; j < kIntervals.size(); ++j) {
      const Interval& I = kIntervals[i];
      const Interval& J = kIntervals[j];
      double expect = 0.0;
      for (const auto& c : comps) {
        expect += brute_force(
            [&](double u) { return c.sigma * c.sigma * std::exp(-std::abs(u) / c.tau_s); }, I, J,
            c.tau_s);
      }
      expect += t.random_walk * t.random_walk * brute_force_min(I, J);
      const double ci = I.start_s + 0.5 * I.duration_s, cj = J.start_s + 0.5 * J.duration_s;
      expect += t.ramp * t.ramp * ci * cj;
      if (i == j) {
        expect += t.white * t.white / I.duration_s;
        expect += 2 * t.quantisation * t.quantisation / (I.duration_s * I.duration_s);
      }
      if ((i == 1 && j == 3) || (i == 3 && j == 1)) {  // touching: shared boundary sample
        expect -= t.quantisation * t.quantisation / (I.duration_s * J.duration_s);
      }
      EXPECT_NEAR(C(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)), expect,
                  2e-6 * std::abs(expect) + 1e-12)
          << i << "," << j;
    }
  }
  // Positive definite.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
}

TEST(DwellCovariance, RandomWalkExactValues) {
  NoiseTerms t;
  t.random_walk = 2.0;
  const Eigen::MatrixXd C = dwell_mean_covariance(t, {{100.0, 30.0}, {0.0, 60.0}});
  EXPECT_NEAR(C(0, 0), 4.0 * (100.0 + 10.0), 1e-12);  // K^2 (a + T/3)
  EXPECT_NEAR(C(1, 1), 4.0 * 20.0, 1e-12);
  EXPECT_NEAR(C(0, 1), 4.0 * 30.0, 1e-12);  // K^2 x centre of the earlier one
  // The Allan variance from the covariance of two adjacent clusters: K^2 tau/3.
  const Eigen::MatrixXd A = dwell_mean_covariance(t, {{500.0, 40.0}, {540.0, 40.0}});
  EXPECT_NEAR(0.5 * (A(0, 0) + A(1, 1) - 2 * A(0, 1)), 4.0 * 40.0 / 3.0, 1e-10);
}

TEST(DwellCovariance, AllanVarianceOfEveryTermFromAdjacentClusters) {
  // For each term, (Var m1 + Var m2 - 2 Cov)/2 of adjacent clusters of length tau is the
  // Allan variance of noise_terms.hpp (the flicker term to the GM-sum accuracy, 1 %).
  for (int term = 0; term < 5; ++term) {
    NoiseTerms t;
    (term == 0   ? t.quantisation
     : term == 1 ? t.white
     : term == 2 ? t.flicker
     : term == 3 ? t.random_walk
                 : t.ramp) = 0.5;
    for (double tau : {3.0, 100.0, 1e4}) {
      const Eigen::MatrixXd A = dwell_mean_covariance(t, {{7.0, tau}, {7.0 + tau, tau}});
      const double avar = 0.5 * (A(0, 0) + A(1, 1) - 2 * A(0, 1));
      EXPECT_NEAR(avar / allan_variance(t, tau), 1.0, term == 2 ? 0.01 : 1e-9)
          << "term " << term << " tau " << tau;
    }
  }
}

TEST(DwellCovariance, LongDwellsCannotAverageFlickerAway) {
  NoiseTerms b;
  b.flicker = 0.005;
  b.white = 0.001;  // white negligible: B dominates
  const double v300 = dwell_mean_covariance(b, {{0, 300}})(0, 0);
  const double v10h = dwell_mean_covariance(b, {{0, 36000}})(0, 0);
  EXPECT_GT(v10h, 0.5 * v300);  // vs 1/120 for white noise
  NoiseTerms w;
  w.white = 0.03;
  EXPECT_NEAR(
      dwell_mean_covariance(w, {{0, 36000}})(0, 0) / dwell_mean_covariance(w, {{0, 300}})(0, 0),
      1.0 / 120.0, 1e-12);
  // The single GM of the legacy model does average away (why it is not bias instability).
  NoiseTerms g;
  g.gauss_markov = {0.005, 100.0};
  EXPECT_LT(dwell_mean_covariance(g, {{0, 36000}})(0, 0),
            0.05 * dwell_mean_covariance(g, {{0, 300}})(0, 0));
}

TEST(DwellCovariance, InvalidIntervalsNameTheField) {
  NoiseTerms t;
  t.white = 1.0;
  try {
    dwell_mean_covariance(t, {{0, 100}, {50, 100}});
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("intervals[1]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dwell_mean_covariance(t, {{0, 0.0}}), OptionError);
  EXPECT_THROW(dwell_mean_covariance(t, {{-1, 10.0}}), OptionError);
  EXPECT_NO_THROW(dwell_mean_covariance(t, {{100, 100}, {0, 100}}));  // touching, any order
}

TEST(DwellSampler, DrawsHaveTheCovariance) {
  NoiseTerms t;
  t.white = 0.3;
  t.flicker = 0.05;
  t.random_walk = 1e-3;
  const Eigen::MatrixXd C = dwell_mean_covariance(t, kIntervals);
  const int count = 20000;
  const Eigen::MatrixXd draws = draw_dwell_means(t, kIntervals, count, 42);
  const Eigen::MatrixXd S = draws * draws.transpose() / count;  // mean 0 known
  for (Eigen::Index i = 0; i < C.rows(); ++i) {
    // Var of a sample variance: 2 C_ii^2/count: 5 sigma = 5 %.
    EXPECT_NEAR(S(i, i) / C(i, i), 1.0, 5.0 * std::sqrt(2.0 / count)) << i;
    for (Eigen::Index j = 0; j < i; ++j) {
      const double r = C(i, j) / std::sqrt(C(i, i) * C(j, j));
      const double rs = S(i, j) / std::sqrt(S(i, i) * S(j, j));
      EXPECT_NEAR(rs, r, 5.0 * (1 - r * r) / std::sqrt(count) + 1e-3) << i << "," << j;
    }
  }
  // Deterministic; semi-definite (ramp only, rank 1) handled.
  EXPECT_EQ(draw_dwell_means(t, kIntervals, 3, 7), draw_dwell_means(t, kIntervals, 3, 7));
  NoiseTerms r;
  r.ramp = 1e-3;
  const Eigen::MatrixXd dr = draw_dwell_means(r, kIntervals, 2, 1);
  // m_i = R xi c_i: ratios of dwell means are ratios of centres.
  EXPECT_NEAR(dr(1, 0) / dr(0, 0), (2000.0 + 30.0) / (10.0 + 150.0), 1e-6);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Identity(2, 2);
  bad(0, 1) = bad(1, 0) = 2.0;
  EXPECT_THROW(DwellMeanSampler{bad}, OptionError);
}

TEST(BiasWander, RateRandomWalkHasTheClosedForm) {
  // x = K W(t): the mean over [T, T + H] minus the mean over [0, T] has variance K^2 (T + H)/3
  // (double integrals of min(s, t), worked by hand).
  NoiseTerms rrw;
  rrw.random_walk = 0.02;
  const double T = 1800.0, H = 7200.0;
  const double v = bias_wander_variance(rrw, {{0.0, T}}, {1.0}, H);
  EXPECT_NEAR(v, rrw.random_walk * rrw.random_walk * (T + H) / 3.0, 1e-12 * v);
}

TEST(BiasWander, FlickerWanderGrowsWithTheBandAndTheHorizon) {
  NoiseTerms b;
  b.flicker = 0.005;
  const std::vector<Interval> dwells = {{0.0, 300.0}, {320.0, 300.0}};
  const std::vector<double> w = {0.5, 0.5};
  FlickerBand narrow, wide;
  wide.tau_max_s = 1e8;
  const double a = bias_wander_variance(b, dwells, w, 3600.0, narrow);
  const double c = bias_wander_variance(b, dwells, w, 86400.0, narrow);
  const double d = bias_wander_variance(b, dwells, w, 86400.0, wide);
  EXPECT_GT(a, 0.0);
  EXPECT_GT(c, a);
  EXPECT_GT(d, c);
  // Of the order of the flicker floor 0.664 B at these time scales.
  EXPECT_GT(std::sqrt(c), 0.3 * 0.664 * b.flicker);
  EXPECT_LT(std::sqrt(c), 5.0 * 0.664 * b.flicker);
}

}  // namespace
}  // namespace fogcal::noise
