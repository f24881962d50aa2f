#include "fogcal/calib/three_phase.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "calib_test_util.hpp"
#include "fogcal/calib/estimator.hpp"
#include "fogcal/calib/gauge.hpp"
#include "fogcal/calib/mcs_study.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/model/indicator.hpp"

namespace fogcal::calib {
namespace {

// The paper's Table 1 box half-widths around its preset.
std::array<double, kNumCoefficients> paper_half_widths() {
  return box_half_widths(Coefficients::paper_preset(), BoxKind::paper, Prior{});
}

// A truth inside the paper's boxes: K and w0 moved by 30 % of their half-widths with
// alternating signs; each misalignment pair (ij, ji) moved by 30 % of its half-widths with the
// same sign, so that every observable sum Egij + Egji is 30 % of its box away from the preset.
Coefficients in_box_truth() {
  const auto h = paper_half_widths();
  Coefficients t = Coefficients::paper_preset();
  double sign = 1.0;
  for (int i = 0; i < 6; ++i, sign = -sign) t[i] += 0.3 * sign * h[static_cast<std::size_t>(i)];
  for (int pair = 0; pair < 3; ++pair, sign = -sign) {
    for (int e : kMisalignmentPairs[static_cast<std::size_t>(pair)]) {
      t[e] += 0.3 * sign * h[static_cast<std::size_t>(e)];
    }
  }
  return t;
}

TEST(ThreePhase, IndicatorSigmaDefectScalesByLambdaSquared) {
  // Scale all K by l and w0 by 1/l: w_hat -> w_hat / l, d_k -> |w_k|^2 / l^2 - w_ie^2, so
  // sigma falls by l^2 and its minimum runs off to K -> infinity. rms does not.
  StaticSimOptions sim;
  sim.seed = 5;
  const StaticPositions data = simulate_static(sim).positions;
  Coefficients c = Coefficients::paper_preset();
  const double s1 = indicator_sigma(c.data(), data.N);
  const double r1 = indicator_rms(c.data(), data.N);
  for (double lambda : {2.0, 10.0}) {
    Coefficients sc = c;
    for (int i = 0; i < 3; ++i) {
      sc[Kgx + i] *= lambda;
      sc[wxo + i] /= lambda;
    }
    EXPECT_NEAR(indicator_sigma(sc.data(), data.N), s1 / (lambda * lambda), 1e-9 * s1);
    // rms sees the offset |w|^2/l^2 - w_ie^2 and grows.
    EXPECT_GT(indicator_rms(sc.data(), data.N), 100.0 * r1);
  }
}

// Median over seeds of |q - q_true|: a swarm's single run is chaotic (a change in the last bit
// of the indicator changes its path), the median over a few seeds is a stable property.
ObservableVector median_error(const std::string& method, IndicatorKind kind, int max_cycles,
                              double* worst_indicator_ratio) {
  const Coefficients truth = in_box_truth();
  const StaticPositions data = testing::noise_free_positions(truth);
  const ObservableVector qt = observable_part(truth);
  const int seeds = 5;
  std::vector<ObservableVector> errs;
  *worst_indicator_ratio = 0.0;
  for (int seed = 1; seed <= seeds; ++seed) {
    ThreePhaseOptions o;
    o.method = method;
    o.indicator = kind;
    o.seed = static_cast<std::uint64_t>(seed);
    o.max_cycles = max_cycles;
    const ThreePhaseResult r = recalibrate_three_phase(data, Coefficients::paper_preset(), o);
    errs.push_back((observable_part(r.coefficients) - qt).cwiseAbs());
    *worst_indicator_ratio =
        std::max(*worst_indicator_ratio, r.indicator_value / r.indicator_preset);
  }
  ObservableVector med;
  for (int i = 0; i < kNumObservable; ++i) {
    std::vector<double> v;
    for (const auto& e : errs) v.push_back(e[i]);
    std::nth_element(v.begin(), v.begin() + seeds / 2, v.end());
    med[i] = v[static_cast<std::size_t>(seeds / 2)];
  }
  return med;
}

class ThreePhaseMethods : public ::testing::TestWithParam<std::string> {};

TEST_P(ThreePhaseMethods, NoiseFreeRecoversObservableCombinations) {
  const ObservableVector qt = observable_part(in_box_truth());
  const ObservableVector q0 = observable_part(Coefficients::paper_preset());
  double worst = 0.0;
  const ObservableVector med = median_error(GetParam(), IndicatorKind::rms, 5, &worst);
  // Measured: the indicator falls 100x to 1000x (0.38 -> ~4e-4 .. 7e-3 (deg/h)^2).
  EXPECT_LT(worst, 0.05) << GetParam();
  for (int i = 0; i < 6; ++i) {
    // K and w0: the median run is at least 4x closer to the truth than the preset was
    // (measured with 5 cycles: Kgz, the weakest, 6x to 40x depending on the method and the
    // optimiser version, the rest 10x to 1e4x; with 3 cycles NAFSA's Kgz is only ~2x better).
    EXPECT_LT(med[i], 0.25 * std::abs(q0[i] - qt[i])) << GetParam() << " " << kObservableNames[i];
  }
  // Misalignment sums: the median run is clearly closer to the truth than the preset
  // (returning the preset fails this; measured: SAFSA's Egyz+Egzy, the weakest, 0.59 of the
  // preset's error). The swarms settle early, so the sums are not recovered tightly.
  for (int i = 6; i < 9; ++i) {
    EXPECT_LT(med[i], 0.7 * std::abs(q0[i] - qt[i])) << GetParam() << " " << kObservableNames[i];
  }
}

INSTANTIATE_TEST_SUITE_P(Swarms, ThreePhaseMethods, ::testing::Values("nafsa", "oafsa", "safsa"));

TEST(ThreePhase, NafsaNoiseFreeRecoversTightlyWithRms) {
  const ObservableVector qt = observable_part(in_box_truth());
  double worst = 0.0;
  const ObservableVector med = median_error("nafsa", IndicatorKind::rms, 5, &worst);
  for (int i = 0; i < 3; ++i) EXPECT_LT(med[i], 1e-5 * qt[i]) << i;  // 10 ppm
  for (int i = 3; i < 6; ++i) EXPECT_LT(med[i], 1e-5) << i;          // deg/h
  for (int i = 6; i < 9; ++i) EXPECT_LT(med[i], 1e-6) << i;          // rad
}

TEST(ThreePhase, SigmaLeavesTheCommonScaleToTheBox) {
  // Noise-free, sigma recovers the ratios of the scale factors but not their common scale: the
  // direction (K l, w0 / l) is nearly flat for sigma (see the lambda^2 test), and NAFSA stops
  // wherever the box and the weak bias coupling leave it.
  const Coefficients truth = in_box_truth();
  const StaticPositions data = testing::noise_free_positions(truth);
  ThreePhaseOptions o;
  o.indicator = IndicatorKind::sigma;
  o.max_cycles = 5;
  const ThreePhaseResult r = recalibrate_three_phase(data, Coefficients::paper_preset(), o);
  double ratio_error = 0.0;
  for (int i = 1; i < 3; ++i) {
    const double e = std::abs(
        r.coefficients[Kgx + i] / r.coefficients[Kgx] / (truth[Kgx + i] / truth[Kgx]) - 1.0);
    EXPECT_LT(e, 2e-6) << i;
    ratio_error = std::max(ratio_error, e);
  }
  EXPECT_LT(r.indicator_value, 1e-3 * r.indicator_preset);
  // The common scale: with sigma it is off by far more than the ratios; rms, on the same data
  // and seed, pins it.
  auto common_scale_error = [&](const Coefficients& c) {
    double s = 0.0;
    for (int i = 0; i < 3; ++i) s += c[Kgx + i] / truth[Kgx + i];
    return std::abs(s / 3.0 - 1.0);
  };
  o.indicator = IndicatorKind::rms;
  const ThreePhaseResult rr = recalibrate_three_phase(data, Coefficients::paper_preset(), o);
  const double sigma_scale = common_scale_error(r.coefficients);
  const double rms_scale = common_scale_error(rr.coefficients);
  std::printf("common scale error: sigma %.3g, rms %.3g; ratio error %.3g\n", sigma_scale,
              rms_scale, ratio_error);
  EXPECT_GT(sigma_scale, 10.0 * ratio_error);
  EXPECT_GT(sigma_scale, 10.0 * rms_scale);
}

TEST(ThreePhase, PhasesLoggedInPaperOrderAndMonotone) {
  StaticSimOptions sim;
  const StaticPositions data = simulate_static(sim).positions;
  ThreePhaseOptions o;
  o.max_cycles = 2;
  o.cycle_tolerance = 0.0;
  const ThreePhaseResult r = recalibrate_three_phase(data, Coefficients::paper_preset(), o);
  ASSERT_EQ(r.phases.size(), 6u);
  const Category order[3] = {Category::scale_factor, Category::bias, Category::misalignment};
  double prev = r.indicator_preset;
  for (std::size_t k = 0; k < r.phases.size(); ++k) {
    EXPECT_EQ(r.phases[k].category, order[k % 3]);
    EXPECT_EQ(r.phases[k].cycle, static_cast<int>(k / 3));
    EXPECT_FALSE(r.phases[k].result.log.empty());
    EXPECT_LE(r.phases[k].indicator_before, prev + 1e-300);
    prev = std::min(prev, r.phases[k].indicator_after);
  }
  EXPECT_LE(r.indicator_value, r.indicator_preset);
  EXPECT_EQ(r.indicator, IndicatorKind::sigma);
  // Every phase estimate stays in its box preset +- Visual0.
  for (const auto& ph : r.phases) {
    const optim::Bounds box = phase_bounds(Coefficients::paper_preset(), ph.category, o);
    EXPECT_TRUE(box.contains(ph.result.best_x));
  }
}

TEST(ThreePhase, JointVariantRecoversNoiseFree) {
  const Coefficients truth = in_box_truth();
  const StaticPositions data = testing::noise_free_positions(truth);
  ThreePhaseOptions o;
  o.mode = PhaseMode::joint;
  o.indicator = IndicatorKind::rms;
  const ThreePhaseResult r = recalibrate_three_phase(data, Coefficients::paper_preset(), o);
  EXPECT_EQ(r.mode, PhaseMode::joint);
  // One 9-dimensional swarm converges less far than the three phases (measured: K within
  // ~0.02 bit*h/deg); require a large drop of the indicator.
  EXPECT_LT(r.indicator_value, 0.1 * r.indicator_preset) << r.summary();
  // The gauge is held.
  const GaugeVector a = gauge_part(r.coefficients), a0 = gauge_part(Coefficients::paper_preset());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], a0[i], 1e-15);
}

TEST(ThreePhase, SameSeedSameResult) {
  StaticSimOptions sim;
  const StaticPositions data = simulate_static(sim).positions;
  ThreePhaseOptions o;
  o.seed = 99;
  const ThreePhaseResult a = recalibrate_three_phase(data, Coefficients::paper_preset(), o);
  const ThreePhaseResult b = recalibrate_three_phase(data, Coefficients::paper_preset(), o);
  EXPECT_EQ(a.coefficients, b.coefficients);
  o.seed = 100;
  const ThreePhaseResult c = recalibrate_three_phase(data, Coefficients::paper_preset(), o);
  EXPECT_NE(a.coefficients, c.coefficients);
}

TEST(ThreePhase, BadOptions) {
  const StaticPositions data = testing::noise_free_positions();
  const Coefficients p = Coefficients::paper_preset();
  ThreePhaseOptions o;
  o.method = "nosuch";
  EXPECT_THROW(recalibrate_three_phase(data, p, o), OptionError);
  o.method = "lm";
  EXPECT_THROW(recalibrate_three_phase(data, p, o), OptionError);
  o = {};
  o.max_cycles = 0;
  EXPECT_THROW(recalibrate_three_phase(data, p, o), OptionError);
  o = {};
  o.phases[2].fish = 1;
  EXPECT_THROW(recalibrate_three_phase(data, p, o), OptionError);
  o = {};
  o.nafsa.cf_min = 0.9;
  o.nafsa.cf_max = 0.5;
  EXPECT_THROW(recalibrate_three_phase(data, p, o), OptionError);
  o = {};
  o.prior.scale_factor_ppm = -1.0;
  EXPECT_THROW(recalibrate_three_phase(data, p, o), OptionError);
  EXPECT_THROW(parse_enum(kPhaseModeNames, "both", "phases"), OptionError);
  StaticPositions bad = data;
  bad.N(3, 1) = std::nan("");
  EXPECT_THROW(recalibrate_three_phase(bad, p, ThreePhaseOptions{}), InputError);
}

}  // namespace
}  // namespace fogcal::calib
