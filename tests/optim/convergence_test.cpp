// Convergence on the sphere to 1e-8 within a stated budget, for each method that should get
// there (NAFSA with the paper's CF range stalls too often, see below; ABC and GWO are not
// expected to reach 1e-8 on these budgets either). The sphere's optimum is shifted off the box
// centre (shift seed 7).
//
// SAFSA's fixed Step (0.2 of the half-width) cannot reach 1e-8; it is judged against pure random
// search with the same evaluation budget instead, on 10-D functions where random search is poor.
// Measured (median over seeds 1-5, 20000 evaluations, 30 fish): shifted sphere SAFSA 1.6e3 vs
// random 3.6e3, shifted Griewank 17 vs 34. Broken SAFSAs lose to random search there: a step away
// from the target (sphere 5.4e3, Griewank 49), prey accepting worse trials (7.9e3, 61), taking
// the worse of the swarm/follow candidates (1.4e4, 94), fish that never move (8.9e3, 81). Fish
// that see no neighbours (prey only) still beat it; the behaviour tests (safsa_test.cpp) catch
// that. On the 3-D sphere random search gets within 10 and most of these mutants beat it.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fogcal/optim/benchmark_functions.hpp"
#include "fogcal/optim/nafsa.hpp"
#include "fogcal/optim/optimiser.hpp"
#include "optim/detail/random.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

struct Case {
  std::string method;
  int dim;
  std::int64_t budget;
  double expect_below;  // error threshold
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.method << " D=" << c.dim << " budget=" << c.budget;
}

class SphereConvergence : public ::testing::TestWithParam<Case> {};

TEST_P(SphereConvergence, ReachesTheTarget) {
  const Case c = GetParam();
  Problem p = make_benchmark_problem("sphere", c.dim, 7);  // shifted optimum
  MethodOptions o;
  o.method = c.method;
  o.population = c.method == "cmaes" ? 12 : c.method == "xnes" ? 24 : 30;
  o.stop = StopCriteria{};
  o.stop.max_evaluations = c.budget;
  o.stop.target = 1e-8;
  if (c.method == "nafsa") {
    // With the paper's CF ~ U(0,1) Visual collapses within ~20 iterations, so single runs
    // stall at random quality (docs/optimisers.md): judge the median of 11 seeds.
    std::vector<double> best;
    for (std::uint64_t seed = 1; seed <= 11; ++seed) {
      o.seed = seed;
      const OptimResult r = optimise(p, o);
      EXPECT_LE(r.evaluations, c.budget);
      best.push_back(r.best_f);
    }
    std::nth_element(best.begin(), best.begin() + 5, best.end());
    EXPECT_LT(best[5], c.expect_below);
    return;
  }
  o.seed = 2024;
  const OptimResult r = optimise(p, o);
  EXPECT_LT(r.best_f, c.expect_below) << r.summary();
  EXPECT_LE(r.evaluations, c.budget);
}

std::vector<Case> cases() {
  return {
      {"nafsa", 3, 20000, 1.0}, {"oafsa", 3, 40000, 1e-8}, {"pso", 6, 40000, 1e-8},
      {"de", 6, 30000, 1e-8},   {"sade", 6, 30000, 1e-8},  {"cmaes", 6, 6000, 1e-8},
      {"xnes", 6, 15000, 1e-8}, {"abc", 6, 30000, 1e-2},   {"gwo", 6, 20000, 1e-2},
  };
}

INSTANTIATE_TEST_SUITE_P(Methods, SphereConvergence, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return info.param.method; });

/// Best error of `budget` points drawn uniformly in the box.
double random_search_error(const Problem& p, std::int64_t budget, std::uint64_t seed) {
  detail::SwarmRng rng(seed);
  Eigen::VectorXd x(p.dim());
  double best = std::numeric_limits<double>::infinity();
  for (std::int64_t n = 0; n < budget; ++n) {
    for (int k = 0; k < p.dim(); ++k) {
      x[k] = detail::uniform(rng, p.bounds().lower[k], p.bounds().upper[k]);
    }
    best = std::min(best, p(x));
  }
  return best - p.known_minimum;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

class SafsaVersusRandomSearch : public ::testing::TestWithParam<std::string> {};

TEST_P(SafsaVersusRandomSearch, MedianErrorBeatsRandomSearchWithTheSameBudget) {
  const Problem p = make_benchmark_problem(GetParam(), 10, 7);  // shifted optimum
  const std::int64_t budget = 20000;
  std::vector<double> safsa_error, random_error;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    MethodOptions o;
    o.method = "safsa";
    o.population = 30;
    o.stop = StopCriteria{};
    o.stop.max_evaluations = budget;
    o.seed = seed;
    const OptimResult r = optimise(p, o);
    ASSERT_EQ(r.evaluations, budget);
    safsa_error.push_back(r.best_f - p.known_minimum);
    random_error.push_back(random_search_error(p, budget, seed));
  }
  EXPECT_LT(median(safsa_error), median(random_error));
}

INSTANTIATE_TEST_SUITE_P(Functions, SafsaVersusRandomSearch,
                         ::testing::Values("sphere", "griewank"),
                         [](const auto& info) { return info.param; });

TEST(NafsaConvergence, SlowerContractionReachesTheTargetAtD6) {
  Problem p = make_benchmark_problem("sphere", 6, 7);
  NafsaOptions o;
  o.fish = 30;
  o.cf_min = 0.8;
  o.cf_max = 0.95;
  o.stop = StopCriteria{};
  o.stop.max_evaluations = 20000;
  o.stop.target = 1e-8;
  o.seed = 2024;
  const OptimResult r = nafsa(p, o);
  EXPECT_EQ(r.stop, StopReason::target_reached) << r.summary();
}

}  // namespace
}  // namespace fogcal::optim
