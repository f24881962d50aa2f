// OAFSA's schedule (paper eqs. 1-3) and secondary initialisation, and OAFSA runs.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fogcal/optim/oafsa.hpp"
#include "optim/detail/oafsa_behaviours.hpp"
#include "optim/detail/random.hpp"
#include "optim/detail/run_tracker.hpp"
#include "optim/detail/safsa_behaviours.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

namespace sb = detail::safsa;
namespace ob = detail::oafsa;
using detail::SwarmRng;

using test::sphere;
using test::unlimited;

TEST(OafsaBehaviours, AttenuationAtStartAndEnd) {
  EXPECT_DOUBLE_EQ(ob::attenuation(0.0, 5), 1.0);              // G = 0
  EXPECT_DOUBLE_EQ(ob::attenuation(1.0, 5), std::exp(-30.0));  // G = Gmax
  EXPECT_DOUBLE_EQ(ob::attenuation(0.5, 2), std::exp(-7.5));
  EXPECT_DOUBLE_EQ(ob::attenuated(1.0, ob::attenuation(0.0, 5), 1e-3), 1.0 + 1e-3);  // eq. 2
  EXPECT_NEAR(ob::attenuated(0.5, ob::attenuation(1.0, 5), 1e-7), 1e-7, 1e-13);      // eq. 3
  for (double t = 0.0; t < 1.0; t += 0.01) {
    EXPECT_GE(ob::attenuation(t, 5), ob::attenuation(t + 0.01, 5));  // monotone
  }
}

TEST(Oafsa, InvalidOptionsNameTheField) {
  Problem p = sphere(2);
  auto check = test::option_checker<OafsaOptions>([&](const OafsaOptions& o) { oafsa(p, o); });
  check([](OafsaOptions& o) { o.fish = 0; }, "fish");
  check([](OafsaOptions& o) { o.visual0 = 0.0; }, "visual0");
  check([](OafsaOptions& o) { o.step0 = 0.0; }, "step0");
  check([](OafsaOptions& o) { o.visual_min = -1.0; }, "visual_min");
  check([](OafsaOptions& o) { o.step_min = -1.0; }, "step_min");
  check([](OafsaOptions& o) { o.attenuation_exponent = 1; }, "attenuation_exponent");
  check([](OafsaOptions& o) { o.crowd_factor = 0.0; }, "crowd_factor");
  check([](OafsaOptions& o) { o.reinit_patience = 0; }, "reinit_patience");
  check([](OafsaOptions& o) { o.max_reinits = -1; }, "max_reinits");
  check([](OafsaOptions& o) { o.reinit_iteration = 0; }, "reinit_iteration");
  check([](OafsaOptions& o) { o.reinit_scale = 2.0; }, "reinit_scale");
  test::expect_option_error([] { parse_secondary_init("sometimes"); }, "secondary_init");
  EXPECT_EQ(parse_secondary_init("auto"), SecondaryInit::automatic);
  EXPECT_EQ(parse_secondary_init(to_string(SecondaryInit::at_iteration)),
            SecondaryInit::at_iteration);
}

TEST(Oafsa, SecondaryInitialisationAtFixedIterationKeepsTheBest) {
  // The sphere in a +-10 box, recording every point evaluated.
  auto seen = std::make_shared<std::vector<Eigen::VectorXd>>();
  Problem p(
      Bounds::uniform(3, -10.0, 10.0),
      [seen](const Eigen::VectorXd& x) {
        seen->push_back(x);
        return x.squaredNorm();
      },
      "sphere");
  OafsaOptions off, fixed;
  off.secondary_init = SecondaryInit::off;
  fixed.secondary_init = SecondaryInit::at_iteration;
  fixed.reinit_iteration = 10;
  off.stop.max_iterations = fixed.stop.max_iterations = 20;
  const OptimResult a = oafsa(p, off);
  seen->clear();
  const OptimResult b = oafsa(p, fixed);
  // identical up to the re-initialisation, different afterwards
  for (int g = 0; g <= 10; ++g) EXPECT_EQ(a.log[g].current_best, b.log[g].current_best);
  EXPECT_NE(a.log[12].current_best, b.log[12].current_best);

  // The stored best: the best of the evaluations up to iteration 10.
  const LogEntry& at_restart = b.log[10];
  const auto e10 = static_cast<std::size_t>(at_restart.evaluations);
  ASSERT_GE(seen->size(), e10 + static_cast<std::size_t>(fixed.fish));
  std::size_t best = 0;
  for (std::size_t k = 1; k < e10; ++k) {
    if ((*seen)[k].squaredNorm() < (*seen)[best].squaredNorm()) best = k;
  }
  const Eigen::VectorXd stored = (*seen)[best];
  ASSERT_EQ(stored.squaredNorm(), at_restart.best_ever);
  // By iteration 10 the swarm has drifted off the stored best, so that a restart around the
  // current swarm would differ from one around the stored best.
  ASSERT_GT(at_restart.current_best, at_restart.best_ever);
  // The restart is around the stored best: the N - 1 new fish (the evaluations right after row
  // 10) lie within the new Visual0 (visual0 * reinit_scale half-widths) of it. Fish 0 is the
  // stored best itself, not re-evaluated (OafsaBehaviours.SecondaryInitialisationAroundThe-
  // StoredBest). A restart around the current swarm's best fails here.
  const double radius = fixed.visual0 * fixed.reinit_scale * 10.0;
  for (std::size_t k = e10; k < e10 + static_cast<std::size_t>(fixed.fish) - 1; ++k) {
    EXPECT_LE(((*seen)[k] - stored).cwiseAbs().maxCoeff(), radius + 1e-12) << "evaluation " << k;
  }
  // The best so far never worsens across the restart.
  for (std::size_t g = 1; g < b.log.size(); ++g) {
    EXPECT_LE(b.log[g].best_ever, b.log[g - 1].best_ever) << "row " << g;
  }
  EXPECT_LE(b.best_f, at_restart.best_ever);
}

TEST(OafsaBehaviours, SecondaryInitialisationAroundTheStoredBest) {
  Problem p = sphere(2);
  detail::RunTracker tracker(p, unlimited());
  SwarmRng rng(8);
  sb::Context ctx(tracker, rng, 0.5, 0.1, 0.618, 5);
  sb::FishSwarm s;
  sb::initialise(ctx, s, 6);
  const Eigen::VectorXd stored = tracker.best_x();
  const auto before = tracker.evaluations();
  ob::secondary_initialisation(ctx, s, 0.05);
  EXPECT_EQ(tracker.evaluations() - before, 5);  // N - 1: the stored best is not re-evaluated
  EXPECT_EQ(s.x[0], stored);
  EXPECT_DOUBLE_EQ(s.f[0], stored.squaredNorm());
  for (int i = 1; i < 6; ++i) {
    // within Visual0 = 0.05 half-widths (0.5 absolute) of the stored best, in the box
    EXPECT_LE((s.x[i] - stored).cwiseAbs().maxCoeff(), 0.5 + 1e-12);
    EXPECT_TRUE(p.bounds().contains(s.x[i]));
    EXPECT_DOUBLE_EQ(s.f[i], s.x[i].squaredNorm());
  }
}

TEST(Oafsa, AutomaticSecondaryInitialisationTriggersOnStagnation) {
  // A plateau function: nothing improves, so the trigger fires after k iterations (R = 2 times).
  Problem p(Bounds::uniform(2, -1, 1), [](const Eigen::VectorXd&) { return 1.0; });
  OafsaOptions o;
  o.fish = 5;
  o.crowd_factor = 0.01;  // always crowded: every behaviour preys, 12 evaluations per fish
  o.reinit_patience = 3;
  o.max_reinits = 2;
  o.stop.max_iterations = 12;
  OafsaOptions none = o;
  none.max_reinits = 0;
  const OptimResult r = oafsa(p, o), r0 = oafsa(p, none);
  // two re-initialisations of N - 1 = 4 evaluations each
  EXPECT_EQ(r.evaluations - r0.evaluations, 8);
}

TEST(Oafsa, VisualAttenuationConvergesOnSphere) {
  Problem p = sphere(3);
  OafsaOptions o;
  o.stop.max_iterations = 0;
  o.stop.max_evaluations = test::sanitized() ? 20000 : 40000;
  const OptimResult r = oafsa(p, o);
  EXPECT_LT(r.best_f, 1e-8);
}

}  // namespace
}  // namespace fogcal::optim
