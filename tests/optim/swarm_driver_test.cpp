// The swarm driver (optim/detail/swarm_driver.hpp) with a scripted swarm: the order of the
// phases, one log row after initialisation and per iteration, the partial row when the budget
// runs out (during an iteration or the initialisation), the after-log hook, and the shared
// initial swarm.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "optim/detail/random.hpp"
#include "optim/detail/run_tracker.hpp"
#include "optim/detail/swarm_driver.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

/// Evaluates `per_init` points at initialisation and `per_iteration` per iteration, each drawn
/// uniformly in the box from the run's engine, and records what the driver asks of it.
struct ScriptedOptions {
  StopCriteria stop;
  std::uint64_t seed = 1;
  int per_init = 4;
  int per_iteration = 3;
  std::vector<std::string>* calls = nullptr;
};

class ScriptedSwarm {
 public:
  ScriptedSwarm(detail::SwarmRun& run, const ScriptedOptions& o) : run_(run), o_(o) {
    record("construct");
    EXPECT_EQ(run.tracker.evaluations(), 0);
  }
  void initialise() {
    record("initialise");
    for (int k = 0; k < o_.per_init; ++k) evaluate_one();
  }
  void iterate() {
    record("iterate");
    for (int k = 0; k < o_.per_iteration; ++k) evaluate_one();
  }
  double current_best() const { return detail::min_value(f_); }

 protected:
  void record(const std::string& what) {
    o_.calls->push_back(what + " " + std::to_string(run_.tracker.iteration()));
  }

 private:
  void evaluate_one() {
    const Bounds& b = run_.tracker.problem().bounds();
    Eigen::VectorXd x(b.dim());
    for (int k = 0; k < b.dim(); ++k) x[k] = detail::uniform(run_.rng, b.lower[k], b.upper[k]);
    f_.push_back(run_.tracker.evaluate(x));
  }

  detail::SwarmRun& run_;
  const ScriptedOptions& o_;
  std::vector<double> f_;
};

class ScriptedSwarmWithAfterLog : public ScriptedSwarm {
 public:
  using ScriptedSwarm::ScriptedSwarm;
  void after_log() { record("after_log"); }
};

static_assert(detail::Swarm<ScriptedSwarm>);
static_assert(!detail::SwarmWithAfterLog<ScriptedSwarm>);
static_assert(detail::SwarmWithAfterLog<ScriptedSwarmWithAfterLog>);

/// Runs scripted swarms on the sphere in [-10, 10]^2 and keeps what the driver asked of them.
class SwarmDriver : public ::testing::Test {
 protected:
  template <typename S>
  OptimResult run(std::int64_t max_evaluations, int max_iterations, std::uint64_t seed = 1) {
    ScriptedOptions o;
    o.stop.max_evaluations = max_evaluations;
    o.stop.max_iterations = max_iterations;
    o.stop.target = target;
    o.seed = seed;
    o.calls = &calls;
    return detail::run_swarm<S>(problem, o, "scripted");
  }

  Problem problem = test::sphere(2);
  double target = -std::numeric_limits<double>::infinity();
  std::vector<std::string> calls;
};

TEST_F(SwarmDriver, OneRowAfterInitialisationAndPerIteration) {
  const OptimResult r = run<ScriptedSwarm>(0, 4);
  EXPECT_EQ(r.method, "scripted");
  EXPECT_EQ(r.iterations, 4);
  EXPECT_EQ(r.stop, StopReason::max_iterations);
  EXPECT_EQ(r.evaluations, 4 + 4 * 3);
  ASSERT_EQ(r.log.size(), 5u);
  for (std::size_t g = 0; g < r.log.size(); ++g) {
    EXPECT_EQ(r.log[g].iteration, static_cast<int>(g));
    EXPECT_EQ(r.log[g].evaluations, 4 + 3 * static_cast<std::int64_t>(g));
  }
  // the swarm keeps every value, so its current best is the best ever here
  for (const LogEntry& row : r.log) EXPECT_EQ(row.current_best, row.best_ever);
  const std::vector<std::string> expected{"construct 0", "initialise 0", "iterate 1",
                                          "iterate 2",   "iterate 3",    "iterate 4"};
  EXPECT_EQ(calls, expected);
}

TEST_F(SwarmDriver, AfterLogRunsAfterEachIterationsRow) {
  EXPECT_EQ(run<ScriptedSwarmWithAfterLog>(0, 2).log.size(), 3u);
  const std::vector<std::string> expected{"construct 0", "initialise 0", "iterate 1",
                                          "after_log 1", "iterate 2",    "after_log 2"};
  EXPECT_EQ(calls, expected);
}

TEST_F(SwarmDriver, BudgetRunsOutDuringAnIteration) {
  // 4 at initialisation, 3 in iteration 1, then 2 of the 3 of iteration 2
  const OptimResult r = run<ScriptedSwarmWithAfterLog>(9, 100);
  EXPECT_EQ(r.evaluations, 9);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_EQ(r.stop, StopReason::max_evaluations);
  ASSERT_EQ(r.log.size(), 3u);
  EXPECT_EQ(r.log[1].evaluations, 7);
  EXPECT_EQ(r.log[2].evaluations, 9);  // the partial row of iteration 2
  EXPECT_EQ(r.log[2].iteration, 2);
  EXPECT_EQ(r.log[2].best_ever, r.best_f);
  EXPECT_EQ(calls.back(), "iterate 2");  // no after_log for the cut iteration
}

TEST_F(SwarmDriver, BudgetRunsOutDuringInitialisation) {
  const OptimResult r = run<ScriptedSwarm>(2, 100);
  EXPECT_EQ(r.evaluations, 2);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.stop, StopReason::max_evaluations);
  ASSERT_EQ(r.log.size(), 1u);  // one partial row
  EXPECT_EQ(r.log[0].evaluations, 2);
  EXPECT_EQ(r.log[0].current_best, r.best_f);
  EXPECT_TRUE(std::isfinite(r.best_f));
}

TEST_F(SwarmDriver, TargetMetByTheInitialSwarmStopsBeforeAnyIteration) {
  target = 200.0;  // any point of the +-10 box
  const OptimResult r = run<ScriptedSwarm>(0, 50);
  EXPECT_EQ(r.stop, StopReason::target_reached);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.log.size(), 1u);
}

TEST_F(SwarmDriver, SameSeedSameRunOtherSeedOtherRun) {
  const OptimResult a = run<ScriptedSwarm>(0, 5), b = run<ScriptedSwarm>(0, 5),
                    c = run<ScriptedSwarm>(0, 5, 2);
  EXPECT_EQ(a.best_x, b.best_x);
  EXPECT_NE(a.best_x, c.best_x);
}

TEST(SwarmDriverInitialSwarm, UniformFishByFishInTheBox) {
  Problem p(Bounds{Eigen::Vector3d(-1, 0, 10), Eigen::Vector3d(1, 5, 20)},
            [](const Eigen::VectorXd& x) { return x.sum(); });
  detail::RunTracker tracker(p, test::unlimited());
  detail::SwarmRng rng(42), reference(42);
  std::vector<Eigen::VectorXd> x;
  std::vector<double> f;
  detail::initialise_uniform(rng, tracker, 6, x, f);
  ASSERT_EQ(x.size(), 6u);
  EXPECT_EQ(tracker.evaluations(), 6);
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_TRUE(p.bounds().contains(x[i]));
    EXPECT_EQ(f[i], x[i].sum());
    // the draw order results depend on: fish by fish, dimension by dimension
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(x[i][k], detail::uniform(reference, p.bounds().lower[k], p.bounds().upper[k]));
    }
  }
  // cut short by the budget: the fish not evaluated keep +infinity
  StopCriteria three;
  three.max_evaluations = 3;
  detail::RunTracker short_tracker(p, three);
  EXPECT_THROW(detail::initialise_uniform(rng, short_tracker, 5, x, f), detail::BudgetExhausted);
  EXPECT_TRUE(std::isfinite(f[2]));
  EXPECT_EQ(f[3], std::numeric_limits<double>::infinity());
  EXPECT_EQ(detail::min_value(f), std::min({f[0], f[1], f[2]}));
  EXPECT_EQ(detail::min_value({}), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace fogcal::optim
