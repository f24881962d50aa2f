// SAFSA behaviours (Li 2002) tested directly, and SAFSA's option validation.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "fogcal/optim/safsa.hpp"
#include "optim/detail/random.hpp"
#include "optim/detail/run_tracker.hpp"
#include "optim/detail/safsa_behaviours.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

namespace sb = detail::safsa;
using detail::SwarmRng;

using test::sphere;
using test::unlimited;

/// The behaviours' state on `p` (unlimited budget): tracker, engine, context (Visual, Step,
/// crowd factor δ, try_number) and a swarm.
struct Bench {
  Bench(const Problem& p, std::uint64_t seed, double visual, double step, double crowd_factor,
        int try_number)
      : tracker(p, unlimited()),
        rng(seed),
        ctx(tracker, rng, visual, step, crowd_factor, try_number) {}
  detail::RunTracker tracker;
  SwarmRng rng;
  sb::Context ctx;
  sb::FishSwarm s;
};

TEST(SafsaBehaviours, CrowdingTest) {
  // not crowded when n_f / N < δ
  EXPECT_FALSE(sb::is_crowded(0, 10, 0.618));
  EXPECT_FALSE(sb::is_crowded(6, 10, 0.618));
  EXPECT_TRUE(sb::is_crowded(7, 10, 0.618));
  EXPECT_TRUE(sb::is_crowded(5, 10, 0.5));  // n_f / N = δ is crowded
  EXPECT_FALSE(sb::is_crowded(4, 10, 0.5));
}

TEST(SafsaBehaviours, NeighboursInTheScaledSpace) {
  // Box half-widths 1 and 100: (0,0) and (0,50) are 0.5 apart (scaled), (0.6,0) is 0.6 apart.
  Problem p(Bounds{Eigen::Vector2d(-1, -100), Eigen::Vector2d(1, 100)},
            [](const Eigen::VectorXd& x) { return x.squaredNorm(); });
  Bench bench(p, 1, 0.55, 0.1, 0.618, 5);
  auto& [tracker, rng, ctx, s] = bench;
  s.x = {Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 50), Eigen::Vector2d(0.6, 0)};
  s.f = {0.0, 2500.0, 0.36};
  EXPECT_DOUBLE_EQ(ctx.scaled_distance(s.x[0], s.x[1]), 0.5);
  sb::sync_scaled_positions(ctx, s);
  sb::find_neighbours(ctx, s, 0, ctx.neighbourhood);
  EXPECT_EQ(ctx.neighbourhood.count, 1);
  EXPECT_EQ(ctx.neighbourhood.best, 1);
  sb::neighbour_centre(ctx, ctx.neighbourhood);
  EXPECT_DOUBLE_EQ(ctx.neighbourhood.centre[1], 50.0);
}

TEST(SafsaBehaviours, CrowdedSwarmFallsBackToPrey) {
  // Three fish together: n_f / N = 2/3 >= δ = 0.5, so swarm skips the centre and preys.
  Problem p = sphere(2);
  Bench bench(p, 2, 0.5, 0.1, 0.5, 1);
  auto& [tracker, rng, ctx, s] = bench;
  s.x = {Eigen::Vector2d(5, 5), Eigen::Vector2d(5.1, 5), Eigen::Vector2d(4.9, 5)};
  s.f = {50.0, 51.01, 49.01};
  sb::sync_scaled_positions(ctx, s);
  sb::find_neighbours(ctx, s, 0, ctx.neighbourhood);
  ASSERT_EQ(ctx.neighbourhood.count, 2);
  const auto before = tracker.evaluations();
  sb::swarm(ctx, s, 0, ctx.neighbourhood, ctx.swarm_candidate);
  // prey with one try: 1 trial + 1 move (success) or 1 trial + 1 random move: 2 evaluations;
  // the not-crowded path would have evaluated the centre first (3 with a successful step).
  EXPECT_EQ(tracker.evaluations() - before, 2);
  // with δ = 0.9 it is not crowded: the centre (5, 5) is evaluated first; f = 50 is not < 50,
  // so it preys as well: 1 + 2 = 3 evaluations.
  ctx.crowd_factor = 0.9;
  const auto before2 = tracker.evaluations();
  sb::swarm(ctx, s, 0, ctx.neighbourhood, ctx.swarm_candidate);
  EXPECT_EQ(tracker.evaluations() - before2, 3);
}

TEST(SafsaBehaviours, StepTowardMovesAtMostStep) {
  Problem p = sphere(2);
  Bench bench(p, 3, 0.5, 0.1, 0.5, 1);
  auto& [tracker, rng, ctx, s] = bench;
  const Eigen::Vector2d xi(0, 0), target(5, 0);
  Eigen::VectorXd out(2);
  for (int i = 0; i < 100; ++i) {
    sb::step_toward(ctx, xi, target, out);
    EXPECT_LE(ctx.scaled_distance(xi, out), 0.1 + 1e-12);
    EXPECT_GE(out[0], 0.0);
    EXPECT_EQ(out[1], 0.0);
  }
}

TEST(Safsa, InvalidOptionsNameTheField) {
  Problem p = sphere(2);
  auto check = test::option_checker<SafsaOptions>([&](const SafsaOptions& o) { safsa(p, o); });
  check([](SafsaOptions& o) { o.fish = 1; }, "fish");
  check([](SafsaOptions& o) { o.visual = 0.0; }, "visual");
  check([](SafsaOptions& o) { o.step = -1.0; }, "step");
  check([](SafsaOptions& o) { o.crowd_factor = 1.0; }, "crowd_factor");
  check([](SafsaOptions& o) { o.try_number = 0; }, "try_number");
  check([](SafsaOptions& o) { o.stop.max_evaluations = -5; }, "max_evaluations");
}

}  // namespace
}  // namespace fogcal::optim
