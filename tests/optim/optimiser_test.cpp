// optimise() and MethodOptions (optimiser.hpp). The shared run contract (algorithms.md §6), for
// every method behind optimise(): never leaves the box, best ever monotone, evaluations <= budget
// (and = the calls of the objective), same seed => identical log, other seed => other log.
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "fogcal/optim/benchmark_functions.hpp"
#include "fogcal/optim/optimiser.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

/// A shifted sphere on a lopsided box that records any evaluation outside the box and counts
/// every call of the objective and of the residuals.
struct Watched {
  std::shared_ptr<int> outside = std::make_shared<int>(0);
  std::shared_ptr<std::int64_t> calls = std::make_shared<std::int64_t>(0);
  Problem problem;
  explicit Watched(int dim)
      : problem(
            Bounds{Eigen::VectorXd::LinSpaced(dim, -3.0, -1.0),
                   Eigen::VectorXd::LinSpaced(dim, 2.0, 7.0)},
            [o = outside, n = calls, dim](const Eigen::VectorXd& x) {
              ++*n;
              const Bounds b{Eigen::VectorXd::LinSpaced(dim, -3.0, -1.0),
                             Eigen::VectorXd::LinSpaced(dim, 2.0, 7.0)};
              if (!b.contains(x)) ++*o;
              // optimum outside the box on the last axis: pushes fish against the bound
              Eigen::VectorXd c = Eigen::VectorXd::Constant(dim, 0.5);
              c[dim - 1] = 9.0;
              return (x - c).squaredNorm();
            },
            "watched") {
    // residual form for lm: r = x - c
    problem.set_residuals(
        [n = calls, dim](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
          ++*n;
          Eigen::VectorXd c = Eigen::VectorXd::Constant(dim, 0.5);
          c[dim - 1] = 9.0;
          r = x - c;
        },
        dim);
  }
};

class ContractTest : public ::testing::TestWithParam<std::string> {};

MethodOptions options_for(const std::string& method, std::int64_t budget, std::uint64_t seed) {
  MethodOptions o;
  o.method = method;
  o.population = 12;
  o.stop = StopCriteria{};
  o.stop.max_evaluations = budget;
  o.seed = seed;
  return o;
}

TEST_P(ContractTest, StaysInBoxMonotoneWithinBudget) {
  Watched w(4);
  const std::int64_t budget = 1237;  // not a multiple of any iteration's cost
  const OptimResult r = optimise(w.problem, options_for(GetParam(), budget, 7));
  EXPECT_EQ(*w.outside, 0) << "evaluations outside the box";
  EXPECT_TRUE(w.problem.bounds().contains(r.best_x));
  EXPECT_LE(r.evaluations, budget);
  EXPECT_EQ(r.evaluations, *w.calls);  // the tracker counts every call
  ASSERT_FALSE(r.log.empty());
  EXPECT_EQ(r.log.front().iteration, 0);
  for (std::size_t i = 1; i < r.log.size(); ++i) {
    EXPECT_LE(r.log[i].best_ever, r.log[i - 1].best_ever) << "row " << i;
    EXPECT_GE(r.log[i].evaluations, r.log[i - 1].evaluations) << "row " << i;
    EXPECT_GE(r.log[i].iteration, r.log[i - 1].iteration) << "row " << i;
  }
  for (const auto& row : r.log) EXPECT_GE(row.current_best, row.best_ever);
  EXPECT_DOUBLE_EQ(r.log.back().best_ever, r.best_f);
  EXPECT_EQ(r.log.back().evaluations, r.evaluations);
  if (GetParam() != "lm") {
    EXPECT_EQ(r.evaluations, budget);  // swarms use the whole budget
    EXPECT_EQ(r.stop, StopReason::max_evaluations);
  }
  EXPECT_FALSE(r.summary().empty());
}

TEST_P(ContractTest, IterationBudget) {
  Watched w(3);
  MethodOptions o = options_for(GetParam(), 0, 3);
  o.stop.max_iterations = 5;
  const OptimResult r = optimise(w.problem, o);
  EXPECT_LE(r.iterations, 5);
  if (GetParam() != "lm") {
    EXPECT_EQ(r.iterations, 5);
    EXPECT_EQ(r.stop, StopReason::max_iterations);
    EXPECT_EQ(r.log.size(), 6u);  // initialisation + one row per iteration
  }
}

TEST_P(ContractTest, SameSeedSameLogOtherSeedOtherLog) {
  auto run = [&](std::uint64_t seed) {
    Watched w(4);
    return optimise(w.problem, options_for(GetParam(), 800, seed));
  };
  const OptimResult a = run(11), b = run(11), c = run(12);
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    EXPECT_EQ(a.log[i].evaluations, b.log[i].evaluations);
    EXPECT_EQ(a.log[i].current_best, b.log[i].current_best);  // bit-identical
    EXPECT_EQ(a.log[i].best_ever, b.log[i].best_ever);
  }
  EXPECT_EQ(a.best_x, b.best_x);
  if (GetParam() != "lm") {  // lm is deterministic by design
    bool differs = a.log.size() != c.log.size();
    for (std::size_t i = 0; !differs && i < a.log.size(); ++i) {
      differs = a.log[i].current_best != c.log[i].current_best;
    }
    EXPECT_TRUE(differs);
  }
}

TEST_P(ContractTest, TargetStopsTheRun) {
  Watched w(3);
  MethodOptions o = options_for(GetParam(), 20000, 5);
  // The box holds the minimum at (0.5, 0.5, 7): f = (9 - 7)^2 = 4.
  o.stop.target = 4.5;
  const OptimResult r = optimise(w.problem, o);
  EXPECT_EQ(r.stop, StopReason::target_reached);
  EXPECT_LE(r.best_f, o.stop.target);
  EXPECT_LT(r.evaluations, 20000);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, ContractTest, ::testing::ValuesIn(available_methods()),
                         [](const auto& info) { return info.param; });

TEST(Optimise, RejectsBadOptionsNamingTheField) {
  Watched w(2);
  MethodOptions o;
  o.method = "simplex";
  test::expect_option_error([&] { optimise(w.problem, o); }, "method");
  o.method = "nafsa";
  o.population = 1;
  test::expect_option_error([&] { optimise(w.problem, o); }, "population");
  o.population = 10;
  o.stop.max_iterations = 0;
  o.stop.max_evaluations = 0;
  test::expect_option_error([&] { optimise(w.problem, o); }, "max_evaluations");
  o.stop.max_iterations = -1;
  test::expect_option_error([&] { optimise(w.problem, o); }, "max_iterations");
  o.stop.max_iterations = 10;
  o.method = "cmaes";
  o.population = 3;
  test::expect_option_error([&] { optimise(w.problem, o); }, "population");
}

TEST(Optimise, LmNeedsResiduals) {
  Problem p(Bounds::uniform(2, -1, 1), [](const Eigen::VectorXd& x) { return x.squaredNorm(); });
  MethodOptions o;
  o.method = "lm";
  test::expect_option_error([&] { optimise(p, o); }, "residuals");
  EXPECT_EQ(available_methods(p).back(), "xnes");
  EXPECT_EQ(available_methods().front(), "nafsa");
}

}  // namespace
}  // namespace fogcal::optim
