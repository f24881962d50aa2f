// judge: the navigation verdict over noise realisations -- statistics, pairwise probabilities,
// the linear model's prediction, determinism whatever the thread count.
#include "fogcal/judge/judge.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../test_env.hpp"
#include "fogcal/core/error.hpp"
#include "judge_test_util.hpp"

namespace fogcal::judge {
namespace {

// A short static bench (15 min of navigation at 10 Hz) keeps each realisation cheap.
JudgeOptions short_bench(int runs, int threads) {
  JudgeOptions o;
  o.trajectory = judge_trajectory("static24h", 0.25, 10.0);
  o.truth = Coefficients::paper_preset();
  o.runs = runs;
  o.seed = 11;
  o.threads = threads;
  return o;
}

using testing::biased_set;

TEST(JudgeDistribution, MeanStdAndQuantiles) {
  const Distribution d = distribution({4.0, 1.0, 3.0, 2.0, 5.0});
  EXPECT_DOUBLE_EQ(d.mean, 3.0);
  EXPECT_DOUBLE_EQ(d.std, std::sqrt(2.5));  // n - 1
  EXPECT_DOUBLE_EQ(d.p50, 3.0);
  EXPECT_GE(d.p5, 1.0);
  EXPECT_LT(d.p5, 1.5);
  EXPECT_GT(d.p95, 4.5);
  EXPECT_LE(d.p95, 5.0);
}

TEST(Judge, SameSeedSameVerdictWithOneOrTwoThreads) {
  FOGCAL_RELEASE_ONLY("determinism of two whole judgements");
  const std::vector<CoefficientSet> sets = {biased_set("small", 0.002), biased_set("big", 0.05)};
  const JudgeResult one = judge(short_bench(4, 1), sets);
  const JudgeResult two = judge(short_bench(4, 2), sets);
  ASSERT_EQ(one.sets.size(), 3u);  // the two sets and the truth
  ASSERT_EQ(two.sets.size(), 3u);
  for (std::size_t s = 0; s < one.sets.size(); ++s) {
    EXPECT_EQ(one.sets[s].name, two.sets[s].name);
    EXPECT_EQ(one.sets[s].final_m, two.sets[s].final_m) << one.sets[s].name;
    EXPECT_EQ(one.sets[s].max_m, two.sets[s].max_m) << one.sets[s].name;
    EXPECT_EQ(one.sets[s].bands.horizontal_m.p50, two.sets[s].bands.horizontal_m.p50);
  }
  for (std::size_t p = 0; p < one.pairwise.size(); ++p) {
    EXPECT_EQ(one.pairwise[p].p_a_better, two.pairwise[p].p_a_better);
  }
  // Another seed, other realisations.
  JudgeOptions other = short_bench(4, 2);
  other.seed = 12;
  const JudgeResult three = judge(other, sets);
  EXPECT_NE(three.sets[0].final_m, one.sets[0].final_m);
  // The realisations differ from one another (each run its own noise).
  EXPECT_NE(one.sets[0].final_m[0], one.sets[0].final_m[1]);
}

TEST(Judge, ABadSetLosesToTheTruthAndTheModelPredictsIt) {
  // 0.1 deg/h of bias error moves a 15 min static error by kilometres; the noise by far less.
  const JudgeResult r = judge(short_bench(6, 0), {biased_set("bad", 0.1)});
  ASSERT_EQ(r.sets.size(), 2u);
  const SetVerdict& bad = *r.find("bad");
  const SetVerdict& truth = *r.find("truth");
  EXPECT_EQ(r.runs, 6);
  EXPECT_EQ(bad.final_m.size(), 6u);
  EXPECT_GT(bad.final_error_m.mean, 5.0 * truth.final_error_m.mean);
  EXPECT_GE(bad.max_error_m.p50, bad.final_error_m.p50 - 1e-9);
  EXPECT_LE(bad.final_error_m.p5, bad.final_error_m.p50);
  EXPECT_LE(bad.final_error_m.p50, bad.final_error_m.p95);
  const PairwiseVerdict* p = r.pair("bad", "truth");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->p_a_better, 0.0);
  EXPECT_LE(p->ci_low, p->p_a_better);
  EXPECT_GT(p->ci_high, 0.0);  // six runs do not prove "never"
  EXPECT_GT(p->median_difference_m, 0.0);
  // The linear model at the truth: the truth is predicted at its noise-free error, the bad set
  // near its noise-free error (the bias error alone); no covariance, no spread.
  EXPECT_NEAR(truth.predicted.mean_m, truth.noise_free.errors.final_m, 1e-6);
  EXPECT_NEAR(bad.predicted.mean_m, bad.noise_free.errors.final_m,
              0.05 * bad.noise_free.errors.final_m);
  EXPECT_EQ(bad.predicted.std_m, 0.0);
  // With a covariance the prediction has a spread.
  CoefficientSet uncertain = biased_set("uncertain", 0.1);
  uncertain.covariance = nav::CoefficientCovariance::Zero();
  for (int i : {wxo, wyo, wzo}) (*uncertain.covariance)(i, i) = 0.01 * 0.01;
  JudgeOptions o = short_bench(2, 0);
  o.include_truth = false;
  const JudgeResult u = judge(o, {uncertain});
  EXPECT_GT(u.sets[0].predicted.std_m, 0.0);
  // Bands: one point per output time, 5 % <= 50 % <= 95 %.
  ASSERT_FALSE(bad.bands.t_s.empty());
  ASSERT_EQ(bad.bands.horizontal_m.p50.size(), bad.bands.t_s.size());
  for (std::size_t k = 0; k < bad.bands.t_s.size(); ++k) {
    EXPECT_LE(bad.bands.horizontal_m.p5[k], bad.bands.horizontal_m.p50[k]);
    EXPECT_LE(bad.bands.horizontal_m.p50[k], bad.bands.horizontal_m.p95[k]);
  }
}

TEST(Judge, BadOptionsNameTheField) {
  JudgeOptions o = short_bench(1, 0);
  EXPECT_THROW(judge(o, {}), OptionError);
  o.runs = 3;
  o.threads = -1;
  EXPECT_THROW(judge(o, {}), OptionError);
  EXPECT_THROW(judge_trajectory("static24h", 0.0), OptionError);
  // A negative or NaN rate is an error, not "the trajectory's own rate" (0 is that).
  for (const double rate : {-5.0, std::nan("")}) {
    try {
      judge_trajectory("static24h", 1.0, rate);
      FAIL() << rate << " Hz accepted";
    } catch (const OptionError& e) {
      EXPECT_NE(std::string(e.what()).find("rate_hz"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(judge_trajectory("static24h", 1.0, 0.0).rate_hz, 0.0);
}

}  // namespace
}  // namespace fogcal::judge
