#include "fogcal/calib/planner.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/sim/attitudes.hpp"
#include "fogcal/sim/rotation_simulator.hpp"

namespace fogcal::calib {
namespace {

PlanOptions white_only(double arw) {
  PlanOptions o;
  o.noise = GyroNoiseOptions::datasheet(arw, 0.0);
  o.noise.sf_jitter_ppm = 0.0;
  o.transition_s = 0.0;
  return o;
}

TEST(Planner, WhiteNoiseBoundFallsAsOneOverRootDwell) {
  // Physics, not the planner's own arithmetic: the dwell means of white rate noise have
  // variance N^2 / T, so quadrupling T halves every bound.
  PlanOptions o = white_only(0.0005);
  o.dwell_s = {100.0, 400.0};
  const PlanResult r = plan_experiment(o);
  ASSERT_EQ(r.sets.size(), 1u);
  EXPECT_EQ(r.sets[0].set.attitudes.size(), 24u);
  const PlanPoint& a = r.sets[0].points[0];
  const PlanPoint& b = r.sets[0].points[1];
  EXPECT_NEAR(a.scale_factor_ppm / b.scale_factor_ppm, 2.0, 1e-6);
  EXPECT_NEAR(a.bias_dph / b.bias_dph, 2.0, 1e-6);
  EXPECT_NEAR(a.misalignment_arcsec / b.misalignment_arcsec, 2.0, 1e-6);
  EXPECT_DOUBLE_EQ(a.experiment_s, 24 * 100.0);
}

TEST(Planner, BiasInstabilitySetsAFloorAndIsNamed) {
  // The paper's sensor with a scale-factor target far below what the Earth-rate norm gives:
  // no dwell reaches it, the bound levels off, and flicker is named as the limit.
  PlanOptions o;
  o.noise.sf_jitter_ppm = 0.0;
  o.target = {20.0, 0.0, 0.0};
  const PlanResult r = plan_experiment(o);
  const SetPlan& sp = r.sets[0];
  EXPECT_FALSE(sp.dwell_reaching_target_s);
  EXPECT_EQ(sp.limiting_term, "bias instability (flicker)");
  const auto& pts = sp.points;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    EXPECT_LE(pts[i].scale_factor_ppm, pts[i - 1].scale_factor_ppm * (1.0 + 1e-9));
  }
  // The last decade of dwell gains less than 5 % (white noise alone would gain a factor 3.2).
  EXPECT_GT(pts.back().scale_factor_ppm, 0.95 * pts[pts.size() - 4].scale_factor_ppm);
  EXPECT_NE(r.summary().find("cannot be reached"), std::string::npos);
  EXPECT_NE(r.summary().find("scale factor reaches only"), std::string::npos);
}

TEST(Planner, WhiteNoiseLimitIsNamedWhenItDominates) {
  PlanOptions o = white_only(0.5);
  o.noise.axes[0].flicker = o.noise.axes[1].flicker = o.noise.axes[2].flicker = 1e-6;
  o.target = {1.0, 0.0, 0.0};
  o.dwell_s = {60.0, 600.0};
  const PlanResult r = plan_experiment(o);
  EXPECT_FALSE(r.sets[0].dwell_reaching_target_s);
  EXPECT_EQ(r.sets[0].limiting_term, "white rate noise (ARW)");
}

TEST(Planner, ShortestDwellMeetingTheTargetIsChosen) {
  PlanOptions o = white_only(0.0005);
  o.dwell_s = {30.0, 100.0, 300.0, 1000.0, 3000.0};
  // The bound at 300 s, rounded up a little, as the target: 300 s is the answer.
  const PlanResult probe = plan_experiment(o);
  const PlanPoint& at300 = probe.sets[0].points[2];
  o.target = {at300.scale_factor_ppm * 1.001, at300.bias_dph * 1.001,
              at300.misalignment_arcsec * 1.001};
  const PlanResult r = plan_experiment(o);
  ASSERT_TRUE(r.sets[0].dwell_reaching_target_s);
  EXPECT_DOUBLE_EQ(*r.sets[0].dwell_reaching_target_s, 300.0);
  EXPECT_FALSE(r.sets[0].points[1].meets_target);
  EXPECT_TRUE(r.sets[0].points[3].meets_target);
  EXPECT_NE(r.summary().find("dwell 300 s per attitude reaches the target"), std::string::npos);
}

TEST(Planner, MoreAttitudesGiveATighterBound) {
  PlanOptions o = white_only(0.0005);
  o.dwell_s = {300.0};
  o.sets = {{"12", cube_attitudes_12()}, {"24", cube_attitudes_24()}};
  const PlanResult r = plan_experiment(o);
  ASSERT_EQ(r.sets.size(), 2u);
  EXPECT_GT(r.sets[0].points[0].scale_factor_ppm, r.sets[1].points[0].scale_factor_ppm);
  EXPECT_GT(r.sets[0].points[0].bias_dph, r.sets[1].points[0].bias_dph);
}

TEST(Planner, VerticalAndRotationSourcesShowWhatTheyBuy) {
  // The paper's gyro, a navigation-grade accelerometer, the 24 cube attitudes by hand: each rung
  // of the ladder lowers the scale-factor bound, the rotations by far (a few ppm against ~100+);
  // the norm leaves the individual misalignments gauge-fixed, the vertical determines them.
  PlanOptions o;
  o.dwell_s = {60.0, 300.0};
  o.sources = SourceSet::all();
  const PlanResult r = plan_experiment(o);
  ASSERT_EQ(r.sets.size(), 1u);
  for (const PlanPoint& p : r.sets[0].points) {
    ASSERT_EQ(p.ladder.size(), 3u);
    EXPECT_EQ(p.ladder[0].sources, "norm");
    EXPECT_EQ(p.ladder[2].sources, "norm+vertical+rotation");
    EXPECT_GT(p.ladder[0].scale_factor_ppm, 50.0);
    EXPECT_LT(p.ladder[1].scale_factor_ppm, p.ladder[0].scale_factor_ppm);
    EXPECT_LT(p.ladder[2].scale_factor_ppm, 0.2 * p.ladder[1].scale_factor_ppm);
    EXPECT_LT(p.ladder[2].bias_dph, p.ladder[0].bias_dph * (1 + 1e-9));
    EXPECT_DOUBLE_EQ(p.scale_factor_ppm, p.ladder[2].scale_factor_ppm);
    EXPECT_TRUE(std::isfinite(p.bound.std_coefficients[Egxy]));
  }
  // Longer dwells: the dwell-mean noise falls, the bound with it.
  EXPECT_LT(r.sets[0].points[1].bias_dph, r.sets[0].points[0].bias_dph);
  // norm+vertical alone: two rungs.
  o.sources = SourceSet::norm_vertical();
  o.dwell_s = {300.0};
  const PlanResult v = plan_experiment(o);
  ASSERT_EQ(v.sets[0].points[0].ladder.size(), 2u);
  EXPECT_NEAR(v.sets[0].points[0].scale_factor_ppm, r.sets[0].points[1].ladder[1].scale_factor_ppm,
              1e-6 * v.sets[0].points[0].scale_factor_ppm);
}

TEST(Planner, AnyScheduleTheRotationsDetermineIsPlanned) {
  // The classic 6-position test (the six cube faces): too few for the norm alone, planned with
  // the vertical and the rotations; the rotations determine every gyro coefficient there.
  PlanOptions o;
  o.dwell_s = {200.0};
  o.sets = {{"six",
             {Attitude{0, 0, 0}, Attitude{90, 0, 0}, Attitude{180, 0, 0}, Attitude{-90, 0, 0},
              Attitude{0, 90, 0}, Attitude{0, -90, 0}}}};
  EXPECT_THROW(plan_experiment(o), OptionError);  // the norm: 9 at least
  o.sources = SourceSet::all();
  const PlanResult r = plan_experiment(o);
  const PlanPoint& p = r.sets[0].points[0];
  for (double v : p.bound.std_coefficients) EXPECT_TRUE(std::isfinite(v) && v > 0.0) << v;
  EXPECT_TRUE(std::isnan(p.ladder[0].scale_factor_ppm));  // the norm alone: not all of Kg
  EXPECT_LT(p.scale_factor_ppm, 1000.0);
  // Two attitudes are below the floor.
  o.sets[0].attitudes.resize(2);
  try {
    plan_experiment(o);
    FAIL() << "two attitudes planned";
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3"), std::string::npos) << e.what();
  }
}

// White rate noise alone: the dwell means are independent, Var m_k = N^2/T_k, and the bias
// averaged over the dwells (weights T_k / sum T) has variance N^2 / sum T_k. A constant error of
// every dwell mean is absorbed by the bias alone, so the error against the experiment's average
// has the variance of the error against a constant minus that of the average:
//   vs_experiment^2 = vs_constant^2 - N^2 / sum T_k
// (an identity of the estimator, not the sandwich's own arithmetic).
void expect_white_identity(const PlanPoint& p, double arw_deg_rth, double total_dwell_s) {
  const double avg_var = arw_deg_rth * arw_deg_rth * 3600.0 / total_dwell_s;  // (deg/h)^2
  for (std::size_t a = 0; a < 3; ++a) {
    const double c = p.gyro_bias.vs_constant_dph[a], e = p.gyro_bias.vs_experiment_dph[a];
    ASSERT_TRUE(std::isfinite(c) && std::isfinite(e)) << a;
    EXPECT_LT(e, c) << a;
    EXPECT_NEAR(e * e, c * c - avg_var, 1e-4 * c * c) << a;
  }
}

TEST(Planner, ExperimentAverageBiasIsTheConstantBiasLessTheAverageUnderWhiteNoise) {
  // The norm alone: 24 dwells of 300 s.
  PlanOptions o = white_only(0.0005);
  o.dwell_s = {300.0};
  const PlanResult r = plan_experiment(o);
  expect_white_identity(r.sets[0].points[0], 0.0005, 24 * 300.0);
  // White noise leaves no wander to the average beyond its own: Var(m_H - avg) over 24 h.
  const double wander =
      0.0005 * std::sqrt(1.0 / 24.0 + 3600.0 / (24 * 300.0));  // deg/h: N^2/H + N^2/sum T
  EXPECT_NEAR(r.sets[0].points[0].bias_wander_dph, wander, 1e-9);
  // The hand-rotated schedule with the vertical and the rotations: the same identity over the
  // dwells' averaged lengths.
  o.sources = SourceSet::all();
  const PlanResult imu = plan_experiment(o);
  RotationSimOptions sim = RotationSimOptions::noise_free();
  sim.means_only = true;
  sim.schedule.dwell_s = 300.0;
  double total = 0.0;
  for (const ImuDwell& d : simulate_rotation_schedule(sim).means.dwells) total += d.dwell_s;
  expect_white_identity(imu.sets[0].points[0], 0.0005, total);
}

TEST(Planner, BiasTargetIsJudgedAgainstTheExperimentAverage) {
  // The paper's sensor: flicker makes the constant-bias figure several times the
  // experiment-average one; a bias target between them is met (what a calibration achieves),
  // and the summary says against what.
  PlanOptions o;
  o.dwell_s = {300.0, 3000.0};
  const PlanResult probe = plan_experiment(o);
  const PlanPoint& p = probe.sets[0].points[0];
  EXPECT_LT(p.bias_vs_experiment_dph, 0.5 * p.bias_dph);
  EXPECT_GT(p.bias_wander_dph, p.bias_vs_experiment_dph);
  o.target = {0.0, 0.5 * (p.bias_vs_experiment_dph + p.bias_dph), 0.0};
  const PlanResult r = plan_experiment(o);
  ASSERT_TRUE(r.sets[0].dwell_reaching_target_s);
  EXPECT_DOUBLE_EQ(*r.sets[0].dwell_reaching_target_s, 300.0);
  EXPECT_NE(r.summary().find("against the experiment's average bias"), std::string::npos)
      << r.summary();
  // Below the experiment-average floor: not reached, flicker named.
  o.target = {0.0, 0.5 * p.bias_vs_experiment_dph, 0.0};
  const PlanResult floor = plan_experiment(o);
  EXPECT_FALSE(floor.sets[0].dwell_reaching_target_s);
  EXPECT_EQ(floor.sets[0].limiting_term, "bias instability (flicker)");
  EXPECT_NE(floor.summary().find("bias (against the experiment's average) reaches only"),
            std::string::npos)
      << floor.summary();
  // A longer horizon: the flicker wanders further.
  o.target = {};
  o.horizon_h = 240.0;
  EXPECT_GT(plan_experiment(o).sets[0].points[0].bias_wander_dph, p.bias_wander_dph);
  o.horizon_h = 0.0;
  EXPECT_THROW(plan_experiment(o), OptionError);
}

TEST(Planner, BadOptionsNameTheField) {
  PlanOptions o;
  o.sets = {{"few", {Attitude{}, Attitude{}}}};
  EXPECT_THROW(
      {
        try {
          plan_experiment(o);
        } catch (const OptionError& e) {
          EXPECT_NE(std::string(e.what()).find("at least 9"), std::string::npos);
          throw;
        }
      },
      OptionError);
  o = PlanOptions{};
  o.target.bias_dph = -1.0;
  EXPECT_THROW(plan_experiment(o), OptionError);
  o = PlanOptions{};
  o.dwell_s = {0.1};
  EXPECT_THROW(plan_experiment(o), OptionError);
}

}  // namespace
}  // namespace fogcal::calib
