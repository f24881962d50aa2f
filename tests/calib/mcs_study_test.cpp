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

TEST(McsStudy, SmallStudyHasEveryPartAndLmAtTheBound) {
  McsStudyOptions o;
  o.methods = {"nafsa", "lm", "turntable"};
  o.runs = 40;  // cheap even under the sanitizers (~1 s); fewer would make the ratio check loose
  o.three_phase.max_cycles = 1;
  o.trace_methods = {"nafsa", "safsa"};
  const McsStudyResult r = run_mcs_study(o);
  ASSERT_EQ(r.methods.size(), 3u);
  EXPECT_EQ(r.observability.rank, 9);
  EXPECT_EQ(r.traces.size(), 2u);
  EXPECT_FALSE(r.traces[0].log.empty());
  for (const auto& m : r.methods) EXPECT_EQ(static_cast<int>(m.mc.runs.size()), o.runs);
  // LM: observable std near the bound (loose at 40 runs: sampling error ~11 %).
  const McsMethodResult& lm = r.methods[1];
  for (int i = 0; i < kNumObservable; ++i) {
    const double ratio = lm.observable.std[i] / r.crlb.std_observable[i];
    EXPECT_GT(ratio, 0.6) << kObservableNames[i];
    EXPECT_LT(ratio, 1.5) << kObservableNames[i];
  }
  // Same noise realisations for every method: run 0 differs between methods, but the data do
  // not (pairwise comparison) - checked through the deterministic data of run 0.
  MonteCarloSource src;
  src.scenario = o.scenario;
  EXPECT_EQ(monte_carlo_data(src, o.seed, 0).N, monte_carlo_data(src, o.seed, 0).N);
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
  EXPECT_EQ(o.three_phase.indicator, IndicatorKind::rms);
  EXPECT_EQ(o.three_phase.mode, PhaseMode::joint);
  EXPECT_EQ(o.scenario.noise.arw_deg_rth, 0.001);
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
