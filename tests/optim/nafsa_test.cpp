// NAFSA behaviours (paper eqs. 4-10) tested directly.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "fogcal/optim/nafsa.hpp"
#include "optim/detail/nafsa_behaviours.hpp"
#include "optim/detail/random.hpp"
#include "optim/detail/run_tracker.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

namespace nb = detail::nafsa;
using detail::SwarmRng;

using test::sphere;
using test::unlimited;

/// The behaviours' state on `p` (unlimited budget, try_number 3): tracker, engine, context and
/// a swarm.
struct Bench {
  Bench(const Problem& p, std::uint64_t seed)
      : tracker(p, unlimited()), rng(seed), ctx(tracker, rng, 3) {}
  detail::RunTracker tracker;
  SwarmRng rng;
  nb::Context ctx;
  nb::FishSwarm s;
};

TEST(NafsaBehaviours, ContractionFactorWithinRange) {
  SwarmRng rng(3);
  double lo = 1.0, hi = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double cf = nb::contraction_factor(rng, 0.4, 0.5);  // eq. 4
    ASSERT_GE(cf, 0.4);
    ASSERT_LE(cf, 0.5);
    lo = std::min(lo, cf);
    hi = std::max(hi, cf);
  }
  EXPECT_LT(lo, 0.401);  // covers the range
  EXPECT_GT(hi, 0.499);
  SwarmRng rng2(4);
  for (int i = 0; i < 1000; ++i) {
    const double cf = nb::contraction_factor(rng2, 1e-6, 0.999999);
    ASSERT_GE(cf, 1e-6);
    ASSERT_LE(cf, 0.999999);
  }
}

TEST(NafsaBehaviours, VisualContraction) {
  Eigen::VectorXd v(3);
  v << 5.0, 2.0, 0.1;                          // Table 1, K
  nb::contraction(v, 0.5, Eigen::VectorXd());  // eq. 5
  EXPECT_DOUBLE_EQ(v[0], 2.5);
  EXPECT_DOUBLE_EQ(v[1], 1.0);
  EXPECT_DOUBLE_EQ(v[2], 0.05);
  Eigen::VectorXd floor = Eigen::VectorXd::Constant(3, 0.5);
  nb::contraction(v, 0.1, floor);  // with the floor v_min
  EXPECT_DOUBLE_EQ(v[0], 0.5);
  EXPECT_DOUBLE_EQ(v[1], 0.5);
  EXPECT_DOUBLE_EQ(v[2], 0.5);
}

/// Fish 0 at the optimum of the sphere (the best, it cannot improve); fish 1 at a strict local
/// minimum of a second well, so every individual try fails for both.
TEST(NafsaBehaviours, BestFishNeverMakesTheRandomMove) {
  Problem p(Bounds::uniform(1, -10, 10), [](const Eigen::VectorXd& x) {
    return std::min(x.squaredNorm(), 20.0 + 1000.0 * (x[0] - 5.0) * (x[0] - 5.0));
  });
  Bench bench(p, 1);
  auto& [tracker, rng, ctx, s] = bench;
  s.x = {Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 5.0)};
  s.f = {0.0, 20.0};
  s.best = 0;
  s.visual = Eigen::VectorXd::Constant(1, 0.1);
  for (int rep = 0; rep < 50; ++rep) {
    nb::individual(ctx, s, 0);
    ASSERT_EQ(s.x[0][0], 0.0) << "the best fish moved";
    ASSERT_EQ(ctx.random_moves, rep) << "the best fish made the random move";
    // fish 1 fails every try near x = 5 (values > 20), and moves randomly
    s.x[1][0] = 5.0;
    s.f[1] = 20.0;
    nb::individual(ctx, s, 1);
    ASSERT_EQ(ctx.random_moves, rep + 1);
    ASSERT_NE(s.x[1][0], 5.0);
    ASSERT_EQ(s.best, 0);
  }
}

TEST(NafsaBehaviours, IndividualIsGreedy) {
  Problem p = sphere(2);
  Bench bench(p, 2);
  auto& [tracker, rng, ctx, s] = bench;
  s.x = {Eigen::Vector2d(3.0, -2.0), Eigen::Vector2d(9.0, 9.0)};
  s.f = {13.0, 162.0};
  s.best = 0;
  s.visual = Eigen::Vector2d(1.0, 1.0);
  for (int rep = 0; rep < 100; ++rep) {
    const double before = s.f[0];
    const Eigen::VectorXd x0 = s.x[0];
    const int moves = ctx.random_moves;
    nb::individual(ctx, s, 0);
    if (ctx.random_moves == moves) {
      EXPECT_LE(s.f[0], before);  // eq. 6: only to better or equal
    }
    EXPECT_LE((s.x[0] - x0).cwiseAbs().maxCoeff(), 1.0 + 1e-12);  // within Visual
    EXPECT_DOUBLE_EQ(s.f[0], s.x[0].squaredNorm());
  }
}

TEST(NafsaBehaviours, Eq10BestFishJumpsToTheBetterCentre) {
  Problem p = sphere(1);
  Bench bench(p, 5);
  auto& [tracker, rng, ctx, s] = bench;
  s.x = {Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.2)};
  s.f = {1.0, 1.44};
  s.best = 0;
  s.visual = Eigen::VectorXd::Constant(1, 1.0);
  nb::group(ctx, s);
  // centre 0.1: f = 0.01 < f(best) = 1: the best fish (index 0) is now at the centre.
  EXPECT_DOUBLE_EQ(s.x[0][0], 0.1);
  EXPECT_DOUBLE_EQ(s.f[0], 0.01);
  // fish 1 moved toward the centre (eq. 8), not greedy: anywhere between 1.2 and 0.1
  EXPECT_LE(s.x[1][0], 1.2);
  EXPECT_GE(s.x[1][0], 0.1);
}

TEST(NafsaBehaviours, GroupTowardBestWhenCentreIsWorse) {
  // f = |x - 3|: fish at 2.9 (best), 2.5 and 10; centre 5.13 is worse than fish 0 and 1.
  Problem p(Bounds::uniform(1, -20, 20),
            [](const Eigen::VectorXd& x) { return std::abs(x[0] - 3.0); });
  Bench bench(p, 6);
  auto& [tracker, rng, ctx, s] = bench;
  s.x = {Eigen::VectorXd::Constant(1, 2.9), Eigen::VectorXd::Constant(1, 2.5),
         Eigen::VectorXd::Constant(1, 10.0)};
  s.f = {0.1, 0.5, 7.0};
  s.best = 0;
  s.visual = Eigen::VectorXd::Constant(1, 1.0);
  nb::group(ctx, s);
  EXPECT_DOUBLE_EQ(s.x[0][0], 2.9);  // the best fish stays (no eq. 10)
  EXPECT_GE(s.x[1][0], 2.5);         // eq. 9: toward X_best = 2.9
  EXPECT_LE(s.x[1][0], 2.9);
  EXPECT_LE(s.x[2][0], 10.0);  // eq. 8: toward the centre (better than 7)
  EXPECT_GE(s.x[2][0], 15.4 / 3.0 - 1e-12);
}

TEST(Nafsa, VisualDefaultsToHalfWidthAndSizeIsChecked) {
  Problem p = sphere(3);
  NafsaOptions o;
  o.visual = Eigen::VectorXd::Constant(2, 1.0);
  test::expect_option_error([&] { nafsa(p, o); }, "visual");
  o.visual = Eigen::VectorXd();
  o.visual_min = Eigen::VectorXd::Constant(4, 1.0);
  test::expect_option_error([&] { nafsa(p, o); }, "visual_min");
}

TEST(Nafsa, InvalidOptionsNameTheField) {
  Problem p = sphere(2);
  auto check = test::option_checker<NafsaOptions>([&](const NafsaOptions& o) { nafsa(p, o); });
  check([](NafsaOptions& o) { o.fish = 1; }, "fish");
  check([](NafsaOptions& o) { o.cf_min = 0.0; }, "cf_min");
  check([](NafsaOptions& o) { o.cf_max = 1.0; }, "cf_max");
  check([](NafsaOptions& o) { o.cf_min = 0.6, o.cf_max = 0.5; }, "cf_max");
  check([](NafsaOptions& o) { o.try_number = 0; }, "try_number");
  check([](NafsaOptions& o) { o.visual = Eigen::Vector2d(1.0, -1.0); }, "visual");
  check([](NafsaOptions& o) { o.visual_min = Eigen::Vector2d(1.0, -1.0); }, "visual_min");
  check([](NafsaOptions& o) { o.stop.max_iterations = 0; }, "max_evaluations");
}

TEST(Nafsa, PaperSettingKeepsTheBestAndOftenConverges) {
  // Table 1 setting: 50 fish, 60 iterations, CF in [1e-6, 0.999999] on a 3-D sphere in a +-10
  // box. Visual shrinks by ~e per iteration, so some runs stall early (measured over 21 seeds:
  // median ~5e-7, a third below 1e-8, worst ~0.1).
  Problem p = sphere(3);
  const int runs = 21;  // ~10 ms each even under the sanitizers
  std::vector<double> best;
  for (int seed = 1; seed <= runs; ++seed) {
    NafsaOptions o;  // defaults = the paper's
    o.seed = static_cast<std::uint64_t>(seed);
    const OptimResult r = nafsa(p, o);
    EXPECT_EQ(r.iterations, 60);
    // the current best never rises: the best fish never makes the random move
    for (std::size_t i = 1; i < r.log.size(); ++i) {
      ASSERT_LE(r.log[i].current_best, r.log[i - 1].current_best);
    }
    best.push_back(r.best_f);
  }
  std::sort(best.begin(), best.end());
  EXPECT_LT(best[best.size() / 2], 1e-4);  // median
  EXPECT_LT(best[best.size() / 4], 1e-8);  // first quartile
}

}  // namespace
}  // namespace fogcal::optim
