// RunTracker (optim/detail/run_tracker.hpp): the evaluation count against the budget, the best
// ever, the log rows and the stop decision, with hand-computed expectations.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "optim/detail/run_tracker.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

/// f(x) = x_0 on [-10, 10].
Problem line() {
  return Problem(Bounds::uniform(1, -10, 10), [](const Eigen::VectorXd& x) { return x[0]; });
}

Eigen::VectorXd at(double v) {
  return Eigen::VectorXd::Constant(1, v);
}

TEST(RunTracker, BestEverAndTheEvaluationCap) {
  const Problem p = line();
  StopCriteria stop;
  stop.max_evaluations = 3;
  detail::RunTracker t(p, stop);
  EXPECT_EQ(t.remaining_evaluations(), 3);
  EXPECT_EQ(t.evaluate(at(2.0)), 2.0);
  EXPECT_EQ(t.evaluate(at(-1.0)), -1.0);
  EXPECT_EQ(t.evaluate(at(5.0)), 5.0);  // worse: the best stays
  EXPECT_EQ(t.best_f(), -1.0);
  EXPECT_EQ(t.best_x()[0], -1.0);
  EXPECT_EQ(t.remaining_evaluations(), 0);
  EXPECT_THROW(t.evaluate(at(-9.0)), detail::BudgetExhausted);  // the call is not made
  EXPECT_FALSE(t.count_external());
  EXPECT_EQ(t.evaluations(), 3);
  EXPECT_EQ(t.best_f(), -1.0);
}

TEST(RunTracker, NanCountsAsInfinity) {
  const Problem p(Bounds::uniform(1, -1, 1),
                  [](const Eigen::VectorXd&) { return std::numeric_limits<double>::quiet_NaN(); });
  detail::RunTracker t(p, test::unlimited());
  EXPECT_EQ(t.evaluate(at(0.0)), std::numeric_limits<double>::infinity());
  EXPECT_EQ(t.best_f(), std::numeric_limits<double>::infinity());
}

TEST(RunTracker, ProgressIsTheLargerOfTheBudgetsUsed) {
  const Problem p = line();
  StopCriteria stop;
  stop.max_evaluations = 10;
  stop.max_iterations = 4;
  detail::RunTracker t(p, stop);
  t.evaluate(at(0.0));
  EXPECT_DOUBLE_EQ(t.progress(), 0.1);  // 1/10 evaluations, 0/4 iterations
  t.begin_iteration();
  EXPECT_DOUBLE_EQ(t.progress(), 0.25);  // 1/4 iterations
}

TEST(RunTracker, StagnationCountsRowsWithoutImprovement) {
  const Problem p = line();
  StopCriteria stop;
  stop.max_iterations = 100;
  stop.stagnation_iterations = 2;
  stop.stagnation_tolerance = 0.5;
  detail::RunTracker t(p, stop);
  t.evaluate(at(3.0));
  t.log_row(3.0);  // iteration 0
  EXPECT_FALSE(t.should_stop());
  t.begin_iteration();
  t.evaluate(at(2.8));  // better by 0.2 <= tolerance: not an improvement
  t.log_row(2.8);
  EXPECT_FALSE(t.should_stop());
  t.begin_iteration();
  t.evaluate(at(2.0));  // better by 1.0 than the last improvement (3): resets the count
  t.log_row(2.0);
  EXPECT_FALSE(t.should_stop());
  for (int k = 0; k < 2; ++k) {
    t.begin_iteration();
    t.log_row(2.0);
  }
  EXPECT_TRUE(t.should_stop());
  const OptimResult r = t.finish("m", false);
  EXPECT_EQ(r.stop, StopReason::stagnation);
  EXPECT_EQ(r.iterations, 4);
  ASSERT_EQ(r.log.size(), 5u);
  EXPECT_EQ(r.log[1].best_ever, 2.8);
}

TEST(RunTracker, PartialRowOnlyWhenSomethingHappened) {
  const Problem p = line();
  detail::RunTracker t(p, test::unlimited());
  t.evaluate(at(1.0));
  t.log_row(1.0);
  t.log_partial(1.0);  // no evaluation since the last row: no row
  t.begin_iteration();
  t.evaluate(at(0.5));
  t.log_partial(0.5);
  const OptimResult r = t.finish("m", true);
  ASSERT_EQ(r.log.size(), 2u);
  EXPECT_EQ(r.log[1].evaluations, 2);
  EXPECT_EQ(r.log[1].iteration, 1);
  EXPECT_EQ(r.stop, StopReason::max_evaluations);
}

TEST(RunTracker, TargetWinsOverTheExhaustedBudget) {
  const Problem p = line();
  StopCriteria stop;
  stop.max_evaluations = 2;
  stop.target = -5.0;
  detail::RunTracker t(p, stop);
  t.evaluate(at(-6.0));
  EXPECT_TRUE(t.should_stop());
  EXPECT_EQ(t.finish("m", true).stop, StopReason::target_reached);
}

}  // namespace
}  // namespace fogcal::optim
