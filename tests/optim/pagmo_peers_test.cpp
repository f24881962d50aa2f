// pagmo2 peers through the bounded-problem contract: validation, log rows, stagnation.
#include <string>

#include <gtest/gtest.h>

#include "fogcal/optim/benchmark_functions.hpp"
#include "fogcal/optim/pagmo_peers.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

TEST(PagmoPeers, InvalidOptionsNameTheField) {
  Problem p = make_benchmark_problem("sphere", 3);
  auto check = test::option_checker<PagmoOptions>([&](const PagmoOptions& o) { pagmo_peer(p, o); });
  check([](PagmoOptions& o) { o.algorithm = "nsga2"; }, "algorithm");
  check([](PagmoOptions& o) { o.algorithm = "sade", o.population = 6; }, "population");
  check([](PagmoOptions& o) { o.algorithm = "de", o.population = 4; }, "population");
  check([](PagmoOptions& o) { o.stop.max_iterations = 0; }, "max_evaluations");
  check([](PagmoOptions& o) { o.stop.stagnation_iterations = -1; }, "stagnation_iterations");
}

TEST(PagmoPeers, LogRowPerGeneration) {
  Problem p = make_benchmark_problem("sphere", 3);
  PagmoOptions o;
  o.algorithm = "de";
  o.population = 10;
  o.stop.max_iterations = 7;
  const OptimResult r = pagmo_peer(p, o);
  ASSERT_EQ(r.log.size(), 8u);
  for (std::size_t g = 0; g < r.log.size(); ++g) {
    EXPECT_EQ(r.log[g].iteration, static_cast<int>(g));
    EXPECT_EQ(r.log[g].evaluations, 10 * static_cast<std::int64_t>(g + 1));
  }
}

TEST(PagmoPeers, StagnationStops) {
  Problem p(Bounds::uniform(2, -1, 1), [](const Eigen::VectorXd&) { return 3.0; });
  PagmoOptions o;
  o.algorithm = "pso";
  o.population = 10;
  o.stop.max_iterations = 100;
  o.stop.stagnation_iterations = 4;
  const OptimResult r = pagmo_peer(p, o);
  EXPECT_EQ(r.stop, StopReason::stagnation);
  EXPECT_EQ(r.iterations, 4);
}

}  // namespace
}  // namespace fogcal::optim
