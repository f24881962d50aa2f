#include "fogcal/calib/least_squares.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "calib_test_util.hpp"
#include "fogcal/calib/cramer_rao.hpp"
#include "fogcal/calib/monte_carlo.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/model/indicator.hpp"

namespace fogcal::calib {
namespace {

TEST(LeastSquares, NoiseFreeRecoversObservableCombinationsTo1e9) {
  const Coefficients truth = testing::drifted_truth();
  const Coefficients preset = Coefficients::paper_preset();
  // Truth shares the preset's antisymmetric parts so the gauge-fixed solution is the truth.
  Coefficients t = coefficients_from_observable(observable_part(truth), gauge_part(preset));
  const StaticPositions data = testing::noise_free_positions(t);
  const LeastSquaresResult res = recalibrate_least_squares(data, preset);
  EXPECT_TRUE(res.converged) << res.summary();
  EXPECT_LE(res.iterations, 4) << res.summary();
  EXPECT_GE(res.iterations, 1) << res.summary();
  const ObservableVector q_true = observable_part(t);
  for (int i = 0; i < kNumObservable; ++i) {
    // Relative for K and w0; the misalignment sums relative to their own size.
    EXPECT_NEAR(res.observable[i], q_true[i], 1e-9 * std::abs(q_true[i])) << kObservableNames[i];
  }
  for (int i = 0; i < kNumCoefficients; ++i)
    EXPECT_NEAR(res.coefficients[i], t[i], 1e-9 * std::abs(t[i]));
}

TEST(LeastSquares, AntisymmetricPartsStayAtThePreset) {
  const Coefficients truth = testing::drifted_truth();  // antisymmetric parts differ from preset
  const StaticPositions data = testing::noise_free_positions(truth);
  const Coefficients preset = Coefficients::paper_preset();
  const LeastSquaresResult res = recalibrate_least_squares(data, preset);
  const GaugeVector a = gauge_part(res.coefficients), a0 = gauge_part(preset);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], a0[i], 1e-15);
  // ... and the data still fit (the rotation is invisible): residuals ~ second order in the
  // antisymmetric mismatch (1e-5 rad)^2 * 15 deg/h.
  EXPECT_LT(norm_residuals(res.coefficients.data(), data.N).cwiseAbs().maxCoeff(), 1e-7);
  // The observable sums are recovered up to those second-order terms.
  const ObservableVector q = observable_part(truth);
  for (int i = 6; i < 9; ++i) EXPECT_NEAR(res.observable[i], q[i], 1e-7);
}

TEST(LeastSquares, DegenerateAttitudesRefused) {
  std::vector<Attitude> same(24, Attitude{0.0, 90.0, 0.0});
  const StaticPositions data = testing::noise_free_positions(Coefficients::paper_preset(), same);
  EXPECT_THROW(recalibrate_least_squares(data, Coefficients::paper_preset()), InputError);
}

TEST(LeastSquares, BadOptionsAndPreset) {
  const StaticPositions data = testing::noise_free_positions();
  LeastSquaresOptions o;
  o.max_iterations = 0;
  EXPECT_THROW(recalibrate_least_squares(data, Coefficients::paper_preset(), o), OptionError);
  o = {};
  o.noise.axes[1].white = -1.0;
  EXPECT_THROW(recalibrate_least_squares(data, Coefficients::paper_preset(), o), OptionError);
  Coefficients bad = Coefficients::paper_preset();
  bad[Kgy] = -1.0;
  EXPECT_THROW(recalibrate_least_squares(data, bad), InputError);
}

TEST(LeastSquares, UndeterminedDataRefusedByTheLibrary) {
  // Eight attitudes three times: 24 positions but a quadric of rank < 9; the library itself
  // refuses (not only the CLI).
  std::vector<Attitude> atts;
  for (int rep = 0; rep < 3; ++rep) {
    for (const Attitude& a : std::vector<Attitude>{{0, 0, 0},
                                                   {0, 0, 90},
                                                   {180, 0, 0},
                                                   {180, 0, 90},
                                                   {0, 90, 0},
                                                   {0, 90, 90},
                                                   {0, -90, 0},
                                                   {0, -90, 90}}) {
      atts.push_back(a);
    }
  }
  StaticSimOptions sim;
  sim.attitudes = atts;
  const StaticPositions data = simulate_static(sim).positions;
  EXPECT_THROW(recalibrate_least_squares(data, Coefficients::paper_preset()), InputError);
}

TEST(LeastSquares, GeneralisedWeightsNoWorseThanUnitWeightsUnderFlicker) {
  // With flicker bias instability the dwell means are correlated: GLS (the full covariance) is
  // the best linear unbiased estimator and must scatter no more than unit weights (measured:
  // up to 10 % less; its attaining the bound is the test below).
  StaticSimOptions sim;
  sim.dwell_s = 300.0;
  // 200 runs also under the sanitizers: with 60 the two spreads' sampling error (~9 %) exceeds
  // the 5 % the test allows.
  const int runs = 200;
  auto spread = [&](Weighting w) {
    LeastSquaresOptions lo;
    lo.weighting = w;
    lo.noise = sim.noise;
    std::vector<ObservableVector> qs;
    for (int r = 0; r < runs; ++r) {
      StaticSimOptions s = sim;
      s.seed = 5000 + static_cast<std::uint64_t>(r);
      qs.push_back(
          recalibrate_least_squares(simulate_static(s).positions, sim.truth, lo).observable);
    }
    ObservableVector mean = ObservableVector::Zero(), sd = ObservableVector::Zero();
    for (const auto& q : qs) mean += q / runs;
    for (const auto& q : qs) sd += (q - mean).cwiseAbs2() / (runs - 1);
    return ObservableVector(sd.cwiseSqrt());
  };
  const ObservableVector gls = spread(Weighting::gls), unit = spread(Weighting::unit);
  for (int i = 0; i < kNumObservable; ++i) {
    EXPECT_LT(gls[i], 1.05 * unit[i]) << kObservableNames[i];
  }
}

TEST(CramerRao, MonteCarloStdOfLmAttainsTheFlickerBound) {
  // The acceptance check: with the flicker model the bound matches the Monte Carlo
  // spread of least squares within 10 % at 300 s and 1 h dwells (sampling error of a std over
  // n runs ~ 1/sqrt(2n): 3.5 % at 400 runs).
  for (double dwell : {300.0, 3600.0}) {
    StaticSimOptions sim;
    sim.dwell_s = dwell;
    const int runs = testing::sanitized() ? 150 : 400;
    LeastSquaresOptions lo;
    lo.noise = sim.noise;
    MonteCarloSource src;
    src.scenario = sim;
    MonteCarloOptions mo;
    mo.runs = runs;
    mo.seed = 2024;
    const Coefficients preset = sim.truth;
    const MonteCarloResult mc = run_monte_carlo(
        src,
        [&](const StaticPositions& d, std::uint64_t) {
          const LeastSquaresResult r = recalibrate_least_squares(d, preset, lo);
          RunOutput out;
          out.estimate = r.coefficients;
          return out;
        },
        mo);
    StaticSimOptions clean_sim = sim;
    clean_sim.noise = GyroNoiseOptions::none();
    const StaticPositions clean = simulate_static(clean_sim).positions;
    const CramerRaoBound bound = cramer_rao_bound(clean, sim.truth, lo.noise);
    std::vector<ObservableVector> qs;
    for (const auto& r : mc.runs) qs.push_back(observable_part(r.estimate));
    const double tolerance = testing::sanitized() ? 0.2 : 0.1;
    for (int i = 0; i < kNumObservable; ++i) {
      double mean = 0.0;
      for (const auto& q : qs) mean += q[i];
      mean /= runs;
      double ss = 0.0;
      for (const auto& q : qs) ss += (q[i] - mean) * (q[i] - mean);
      const double sd = std::sqrt(ss / (runs - 1));
      EXPECT_NEAR(sd / bound.std_observable[i], 1.0, tolerance)
          << dwell << " s " << kObservableNames[i] << " std " << sd << " bound "
          << bound.std_observable[i];
    }
  }
}

}  // namespace
}  // namespace fogcal::calib
