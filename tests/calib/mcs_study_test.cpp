#include "fogcal/calib/mcs_study.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "calib_test_util.hpp"
#include "fogcal/core/error.hpp"
#include "fogcal/model/indicator.hpp"

namespace fogcal::calib {
namespace {

TEST(FastIndicator, MatchesTheTemplatedDefinition) {
  StaticSimOptions sim;
  sim.seed = 9;
  const StaticPositions data = simulate_static(sim).positions;
  Coefficients c = testing::drifted_truth();
  for (int trial = 0; trial < 5; ++trial) {
    c[Kgx] *= 1.0 + 1e-4 * trial;
    c[Egyz] += 1e-4 * trial;
    const Eigen::VectorXd d = norm_square_deviations(c.data(), data.N);
    const double mean = d.mean();
    const double sigma = std::sqrt((d.array() - mean).square().mean());
    const double rms = std::sqrt(d.array().square().mean());
    EXPECT_NEAR(indicator_sigma(c.data(), data.N), sigma, 1e-10 * sigma);
    EXPECT_NEAR(indicator_rms(c.data(), data.N), rms, 1e-10 * rms);
  }
}

TEST(McsStudy, SmallStudyHasEveryPartAndComparesMethodsOnTheSameData) {
  McsStudyOptions o;
  o.methods = {"nafsa", "lm", "turntable"};
  o.runs = 12;
  o.estimators.three_phase.max_cycles = 1;
  o.trace_methods = {"nafsa", "safsa"};
  const McsStudyResult r = run_mcs_study(o);
  ASSERT_EQ(r.methods.size(), 3u);
  EXPECT_EQ(r.observability.rank, 9);
  EXPECT_EQ(r.traces.size(), 2u);
  EXPECT_FALSE(r.traces[0].log.empty());
  for (const auto& m : r.methods) EXPECT_EQ(static_cast<int>(m.mc.runs.size()), o.runs);
  // The truth is drawn from the prior, not the preset (the box is not centred on it), and it
  // is reproducible from the seed.
  EXPECT_EQ(r.truth_mode, TruthMode::prior);
  EXPECT_NE(r.truth, r.preset);
  EXPECT_EQ(r.truth, o.resolved_truth());
  for (int i = 0; i < kNumCoefficients; ++i) {
    const double h =
        box_half_widths(r.preset, BoxKind::prior, r.prior)[static_cast<std::size_t>(i)];
    EXPECT_LE(std::abs(r.truth[i] - r.preset[i]), h + 1e-12 * std::abs(r.preset[i]));
  }
  // Every method saw the same realisation in run k: LM's estimate of run k is what LM gives on
  // monte_carlo_data(k), computed independently here; and the realisations differ.
  MonteCarloSource src;
  src.scenario = r.scenario;
  LeastSquaresOptions lo;
  lo.noise = r.scenario.noise;
  for (int k : {0, 5, 11}) {
    const StaticPositions d = monte_carlo_data(src, o.seed, k);
    const LeastSquaresResult lm = recalibrate_least_squares(d, r.preset, lo);
    EXPECT_EQ(lm.coefficients, r.methods[1].mc.runs[static_cast<std::size_t>(k)].estimate) << k;
  }
  EXPECT_NE(monte_carlo_data(src, o.seed, 0).N, monte_carlo_data(src, o.seed, 1).N);
  // RMSE is against the truth: at least the std.
  for (int i = 0; i < kNumCoefficients; ++i) {
    const auto u = static_cast<std::size_t>(i);
    EXPECT_GE(r.methods[1].mc.stats.rmse[u], 0.9 * r.methods[1].mc.stats.std[u]);
  }
}

TEST(McsStudy, PaperSetUpPutsTheTruthAtThePreset) {
  McsStudyOptions o;
  o.methods = {"lm"};
  o.runs = 3;
  o.truth_mode = TruthMode::preset;
  o.trace_methods.clear();
  EXPECT_EQ(run_mcs_study(o).truth, o.preset);
}

TEST(McsStudy, SwarmsHeldByAPaperBoxAreFlagged) {
  // A drifted truth and the paper's tiny boxes on the last misalignments and wzo: the swarm
  // ends on the box edge in (nearly) every run, and the study says so.
  McsStudyOptions o;
  o.methods = {"nafsa"};
  o.runs = 4;
  o.estimators.three_phase.box = BoxKind::paper;
  o.estimators.three_phase.max_cycles = 1;
  o.trace_methods.clear();
  o.truth_mode = TruthMode::given;
  o.truth = o.preset;
  o.truth[wzo] += 0.002;  // 20 x the paper's +-1e-4 deg/h box
  const McsStudyResult r = run_mcs_study(o);
  EXPECT_GE(r.methods[0].mc.stats.at_bound_fraction[wzo], 0.5);  // measured 3 of 4 runs
  EXPECT_GT(r.methods[0].mc.stats.rmse[wzo], 0.0015);
}

TEST(McsStudy, ScenarioJson) {
  const nlohmann::json j = nlohmann::json::parse(R"({
    "lat_deg": 30.0, "dwell_s": 120, "attitudes": "12", "runs": 7, "seed": 5,
    "indicator": "rms", "phases": "joint", "methods": ["lm"],
    "noise": {"arw_deg_rth": 0.001, "bias_instability_dph": 0.0}
  })");
  const McsStudyOptions o = mcs_options_from_json(j, "scenario.json");
  EXPECT_NEAR(o.scenario.site.lat_deg(), 30.0, 1e-12);
  EXPECT_EQ(o.scenario.dwell_s, 120.0);
  EXPECT_EQ(o.scenario.attitudes.size(), 12u);
  EXPECT_EQ(o.runs, 7);
  EXPECT_EQ(o.estimators.three_phase.indicator, IndicatorKind::rms);
  EXPECT_EQ(o.estimators.three_phase.mode, PhaseMode::joint);
  EXPECT_NEAR(o.scenario.noise.arw_deg_rth(), 0.001, 1e-15);
  EXPECT_EQ(o.methods, std::vector<std::string>{"lm"});
  EXPECT_THROW(mcs_options_from_json(nlohmann::json::parse(R"({"latitude": 3})"), "s"), InputError);
  EXPECT_THROW(mcs_options_from_json(nlohmann::json::parse(R"({"noise": {"arw": 1}})"), "s"),
               InputError);
  EXPECT_THROW(mcs_options_from_json(nlohmann::json::parse(R"({"dwell_s": "long"})"), "s"),
               InputError);
  EXPECT_THROW(mcs_options_from_json(nlohmann::json::parse(R"({"methods": ["nosuch"]})"), "s"),
               InputError);
  EXPECT_THROW(mcs_options_from_json(nlohmann::json::parse(R"({"runs": 0})"), "s"), InputError);
}

TEST(McsStudy, DegenerateScenarioRefused) {
  McsStudyOptions o;
  o.scenario.attitudes = std::vector<Attitude>(24, Attitude{});
  o.runs = 2;
  EXPECT_THROW(run_mcs_study(o), InputError);
  o = {};
  o.methods = {"lm", "nosuch"};
  EXPECT_THROW(run_mcs_study(o), OptionError);
}

}  // namespace
}  // namespace fogcal::calib
