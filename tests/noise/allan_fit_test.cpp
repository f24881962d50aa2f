#include "fogcal/noise/allan_fit.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "../test_env.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/core/seed.hpp"
#include "fogcal/noise/noise_generator.hpp"

namespace fogcal::noise {
namespace {

using fogcal::testing::sanitized;

struct Scenario {
  const char* name;
  NoiseTerms truth;
  double dt;
  std::size_t n;
};

double truth_of(const NoiseTerms& t, int k) {
  const double v[] = {t.quantisation, t.white, t.flicker, t.random_walk, t.ramp};
  return v[k];
}

AllanFitResult fit_log(const Scenario& s, std::uint64_t seed, int replicates) {
  NoiseGenerator g(s.truth, s.dt, derive_seed(seed, 1));
  const auto y = g.generate(s.n);
  AllanFitOptions o;
  o.bootstrap_replicates = replicates;
  o.seed = derive_seed(seed, 2);
  return fit_allan_curve(allan_deviation(y, s.dt), o);
}

// Each scenario's log lengths: white 2^17 samples at 10 Hz (3.6 h); random walk and flicker
// 2^17 s at 1 Hz (36 h); ramp 2^15 s; the mix 2^20 s (12 days) at 1 Hz, where K is visible
// over three decades.
Scenario white_only() {
  Scenario s{"white", {}, 0.1, 1u << 17};
  s.truth.white = 1.0;
  return s;
}
Scenario walk_only() {
  Scenario s{"random walk", {}, 1.0, 1u << 17};
  s.truth.random_walk = 0.01;
  return s;
}
Scenario flicker_only() {
  Scenario s{"flicker", {}, 1.0, 1u << 17};
  s.truth.flicker = 1.0;
  return s;
}
Scenario white_ramp() {
  Scenario s{"white + ramp", {}, 1.0, 1u << 18};
  s.truth.white = 1.0;
  s.truth.ramp = 1e-4;
  return s;
}
Scenario gyro_mix(std::size_t n) {
  // u = deg/h: ARW 0.0005 deg/sqrt(h), B 0.005 deg/h, RRW 0.018 (deg/h)/sqrt(h), and a ramp of
  // 3.6e-4 (deg/h)/h that a 12-day log cannot see.
  Scenario s{"gyro mix", {}, 1.0, n};
  s.truth.white = 0.03;
  s.truth.flicker = 0.005;
  s.truth.random_walk = 3e-4;
  s.truth.ramp = 1e-7;
  return s;
}

TEST(AllanFit, EachTermAloneWithinTenPercent) {
  for (const Scenario& s : {white_only(), walk_only(), flicker_only()}) {
    const AllanFitResult r = fit_log(s, 11, 20);
    int spurious = 0;
    for (int k = 0; k < kNumNoiseTerms; ++k) {
      const double truth = truth_of(s.truth, k);
      const FittedTerm& t = r.term[static_cast<std::size_t>(k)];
      if (truth > 0.0) {
        ASSERT_TRUE(t.included) << s.name << " " << r.summary();
        EXPECT_NEAR(t.value / truth, 1.0, 0.10) << s.name << " " << r.summary();
        EXPECT_GT(t.std, 0.0);
      } else {
        spurious += t.included;
        if (!t.included) {
          EXPECT_EQ(t.value, 0.0);
          EXPECT_NE(t.note.find("dropped"), std::string::npos) << t.note;
        }
      }
    }
    EXPECT_LE(spurious, 1) << s.name << " " << r.summary();
  }
  // The ramp alone is deterministic (its Allan variance R^2 tau^2/2 has no scatter).
  Scenario ramp{"ramp", {}, 1.0, 1u << 15};
  ramp.truth.ramp = 1e-3;
  const AllanFitResult r = fit_log(ramp, 3, 10);
  EXPECT_NEAR(r.term[4].value / 1e-3, 1.0, 1e-6) << r.summary();
  EXPECT_FALSE(r.term[1].included);
}

TEST(AllanFit, RealisticMixAndReadOffs) {
  const Scenario s = gyro_mix(sanitized() ? (1u << 18) : (1u << 20));
  const AllanFitResult r = fit_log(s, 5, 20);
  const double tol = sanitized() ? 0.25 : 0.10;
  EXPECT_NEAR(r.terms.white / 0.03, 1.0, tol) << r.summary();
  EXPECT_NEAR(r.terms.flicker / 0.005, 1.0, tol) << r.summary();
  EXPECT_NEAR(r.terms.random_walk / 3e-4, 1.0, tol) << r.summary();
  EXPECT_FALSE(r.term[4].included) << r.summary();  // the invisible ramp
  EXPECT_FALSE(r.term[0].included) << r.summary();  // no quantisation in the data
  // Classic read-offs: N on the -1/2 line, B from the minimum (biased high by the K rise and
  // the white tail), K on the +1/2 line.
  EXPECT_NEAR(r.read_offs.white / 0.03, 1.0, 0.05);
  EXPECT_GT(r.read_offs.flicker, 0.005);
  EXPECT_LT(r.read_offs.flicker, 0.005 * 1.5);
  EXPECT_NEAR(r.read_offs.random_walk / 3e-4, 1.0, 0.3);
  EXPECT_NE(r.summary().find("slope +1/2"), std::string::npos);
  ASSERT_EQ(r.model_adev.size(), r.points + 0u);
}

TEST(AllanFit, QuantisationIsRecovered) {
  // Q from white angle noise (the 3Q^2/tau^2 model), with white rate noise.
  const std::size_t n = 1u << 17;
  const double dt = 0.1, Q = 0.5;
  NoiseTerms w;
  w.white = 1.0;
  NoiseGenerator g(w, dt, 4);
  auto y = g.generate(n);
  NormalSampler normal(8);
  double prev = Q * normal();
  for (auto& v : y) {
    const double e = Q * normal();
    v += (e - prev) / dt;
    prev = e;
  }
  AllanFitOptions o;
  o.bootstrap_replicates = 20;
  const AllanFitResult r = fit_allan_curve(allan_deviation(y, dt), o);
  EXPECT_NEAR(r.terms.quantisation / Q, 1.0, 0.05) << r.summary();
  EXPECT_NEAR(r.terms.white, 1.0, 0.05) << r.summary();
}

// Coverage of the truth by value +- 2 sd over `logs` seeded logs, per term present.
struct Coverage {
  int covered[kNumNoiseTerms] = {}, present[kNumNoiseTerms] = {}, included[kNumNoiseTerms] = {};
  double sum[kNumNoiseTerms] = {}, sum2[kNumNoiseTerms] = {}, sd[kNumNoiseTerms] = {};
};
Coverage coverage(const Scenario& s, int logs, int replicates) {
  Coverage c;
  for (int i = 0; i < logs; ++i) {
    const AllanFitResult r =
        fit_log(s, derive_seed(2024, static_cast<std::uint64_t>(i)), replicates);
    for (int k = 0; k < kNumNoiseTerms; ++k) {
      const double truth = truth_of(s.truth, k);
      if (!(truth > 0.0)) continue;
      const FittedTerm& t = r.term[static_cast<std::size_t>(k)];
      ++c.present[k];
      c.included[k] += t.included;
      c.covered[k] += std::abs(t.value - truth) <= 2.0 * t.std;
      c.sum[k] += t.value;
      c.sum2[k] += t.value * t.value;
      c.sd[k] += t.std;
    }
  }
  return c;
}

TEST(AllanFit, ReportedUncertaintyIsHonest) {
  // Always-on version: 12 logs of white + rate random walk. The reported +-2 sd covers the
  // truth in >= 9 of 12 (expected 95 %: P(<= 8 of 12) < 0.3 %) and the spread of the 12
  // estimates is within a factor 2 of the reported sd -- which the naive weighted-least-
  // squares errors (independent Allan points) are not.
  Scenario s{"white + walk", {}, 1.0, 1u << 16};
  s.truth.white = 1.0;
  s.truth.random_walk = 0.01;
  const int logs = 12;
  const Coverage c = coverage(s, logs, sanitized() ? 10 : 30);
  for (int k : {1, 3}) {
    EXPECT_GE(c.covered[k], 9) << k;
    const double mean = c.sum[k] / logs;
    const double emp = std::sqrt(std::max(0.0, c.sum2[k] / logs - mean * mean) * logs / (logs - 1));
    const double reported = c.sd[k] / logs;
    EXPECT_GT(reported / emp, 0.5) << k;
    EXPECT_LT(reported / emp, 2.0) << k;
  }
  const Coverage naive = coverage(s, 4, 0);
  EXPECT_LT(naive.sd[3] / 4, 0.5 * c.sd[3] / logs) << "naive errors are not smaller?";
}

TEST(AllanFit, DISABLED_CoverageOver100Logs) {
  // Run by hand: --gtest_also_run_disabled_tests --gtest_filter=*CoverageOver100Logs
  for (const Scenario& s :
       {white_only(), walk_only(), flicker_only(), white_ramp(), gyro_mix(1u << 18)}) {
    const int logs = 100;
    const Coverage c = coverage(s, logs, 40);
    for (int k = 0; k < kNumNoiseTerms; ++k) {
      if (c.present[k] == 0) continue;
      if (std::string(s.name) == "gyro mix" && k == 4) {
        // The mix's ramp is below what 3 days can see: it must be dropped, not "covered".
        std::printf("%-14s %-20s included in %d/%d logs (too small to be seen)\n", s.name,
                    "rate ramp R", c.included[k], logs);
        EXPECT_LE(c.included[k], 10);
        continue;
      }
      const double mean = c.sum[k] / logs;
      const double emp = std::sqrt(std::max(0.0, c.sum2[k] / logs - mean * mean));
      std::printf(
          "%-14s %-20s coverage %3d/%d  mean/truth %.4f  empirical sd %.3g  reported sd "
          "%.3g\n",
          s.name, std::string(to_string(static_cast<NoiseTerm>(k))).c_str(), c.covered[k], logs,
          mean / truth_of(s.truth, k), emp, c.sd[k] / logs);
      EXPECT_GE(c.covered[k], 90) << s.name << " " << k;
    }
  }
}

TEST(AllanFit, DeterministicAndValidated) {
  const Scenario s = white_only();
  const AllanFitResult a = fit_log(s, 1, 10), b = fit_log(s, 1, 10);
  EXPECT_EQ(a.terms.white, b.terms.white);
  EXPECT_EQ(a.term[1].std, b.term[1].std);
  AllanFitOptions o;
  o.bootstrap_replicates = 5;
  try {
    o.validate();
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("fit.bootstrap_replicates"), std::string::npos);
  }
  AllanCurve empty;
  EXPECT_THROW(fit_allan_curve(empty), InputError);
}

}  // namespace
}  // namespace fogcal::noise
