// The `fogcal optimise` study: statistics, independence of the thread count, validation.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fogcal/optim/benchmark_study.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

TEST(BenchmarkStudy, Quantiles) {
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5}, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(quantile({4, 1}, 0.25), 1.75);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
  const std::vector<LogEntry> log{{10, 0, 5, 5}, {20, 1, 4, 3}, {30, 2, 2, 1}};
  EXPECT_DOUBLE_EQ(error_at(log, 25, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(error_at(log, 5, 0.0), 5.0);
  EXPECT_DOUBLE_EQ(error_at(log, 100, 0.0), 1.0);
  EXPECT_EQ(milestone_fractions().size(), 14u);
}

TEST(BenchmarkStudy, IndependentOfThreadCount) {
  BenchmarkStudyOptions o;
  o.function = "sphere";
  o.dim = 3;
  o.methods = {"nafsa", "cmaes"};
  o.runs = 5;
  o.max_evaluations = 3000;
  o.population = 20;
  o.threads = 1;
  const auto a = run_benchmark_study(o);
  o.threads = 2;
  const auto b = run_benchmark_study(o);
  ASSERT_EQ(a.methods.size(), 2u);
  for (std::size_t m = 0; m < 2; ++m) {
    EXPECT_EQ(a.methods[m].final_errors, b.methods[m].final_errors);
    EXPECT_EQ(a.methods[m].median_error, b.methods[m].median_error);
    EXPECT_EQ(a.methods[m].milestone_evaluations.back(), 3000);
    EXPECT_EQ(a.methods[m].expected_evaluations_to_target,
              b.methods[m].expected_evaluations_to_target);
    for (std::size_t k = 0; k < a.methods[m].median_error.size(); ++k) {
      EXPECT_LE(a.methods[m].q1_error[k], a.methods[m].median_error[k]);
      EXPECT_LE(a.methods[m].median_error[k], a.methods[m].q3_error[k]);
      if (k > 0) {
        EXPECT_LE(a.methods[m].median_error[k], a.methods[m].median_error[k - 1]);
      }
    }
  }
  EXPECT_EQ(a.methods[1].success_rate, 1.0);  // CMA-ES reaches 1e-8 on the 3-D sphere
  EXPECT_LT(a.methods[1].expected_evaluations_to_target, 3000);
}

TEST(BenchmarkStudy, InvalidOptionsNameTheField) {
  auto check = test::option_checker<BenchmarkStudyOptions>(
      [](const BenchmarkStudyOptions& o) { run_benchmark_study(o); });
  check([](BenchmarkStudyOptions& o) { o.function = "nope"; }, "function");
  check([](BenchmarkStudyOptions& o) { o.dim = 0; }, "dim");
  check([](BenchmarkStudyOptions& o) { o.methods = {"nafsa", "lm"}; }, "methods");
  check([](BenchmarkStudyOptions& o) { o.methods = {}; }, "methods");
  check([](BenchmarkStudyOptions& o) { o.runs = 0; }, "runs");
  check([](BenchmarkStudyOptions& o) { o.max_evaluations = 10; }, "max-evals");
  check([](BenchmarkStudyOptions& o) { o.target = -1; }, "target");
  check([](BenchmarkStudyOptions& o) { o.threads = -2; }, "threads");
}

}  // namespace
}  // namespace fogcal::optim
