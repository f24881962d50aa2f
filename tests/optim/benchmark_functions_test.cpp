// The benchmark functions: known minima, shifted optima, CEC 2014 through pagmo2.
#include <string>

#include <gtest/gtest.h>

#include "fogcal/optim/benchmark_functions.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

TEST(BenchmarkFunctions, KnownMinimumAtTheOptimum) {
  for (int dim : {3, 6, 12, 30}) {
    for (const char* name :
         {"sphere", "ellipsoid", "rosenbrock", "rastrigin", "ackley", "griewank"}) {
      Problem p = make_benchmark_problem(name, dim);
      const Eigen::VectorXd opt =
          Eigen::VectorXd::Constant(dim, std::string(name) == "rosenbrock" ? 1.0 : 0.0);
      EXPECT_NEAR(p(opt), p.known_minimum, 1e-12) << name << " D=" << dim;
      ASSERT_TRUE(p.bounds().contains(opt));
      // anywhere else is worse
      Eigen::VectorXd off = opt;
      off[dim - 1] += 0.3;
      EXPECT_GT(p(off), p.known_minimum) << name;
    }
  }
  Problem s = make_benchmark_problem("sphere", 2);
  EXPECT_DOUBLE_EQ(s(Eigen::Vector2d(3, 4)), 25.0);
  Problem r = make_benchmark_problem("rastrigin", 1);
  EXPECT_NEAR(r(Eigen::VectorXd::Constant(1, 1.0)), 1.0, 1e-12);
  Problem e = make_benchmark_problem("ellipsoid", 2);
  EXPECT_DOUBLE_EQ(e(Eigen::Vector2d(1, 1)), 1.0 + 1e6);
}

TEST(BenchmarkFunctions, ShiftedOptimumInsideTheBox) {
  Problem p = make_benchmark_problem("rastrigin", 6, 42);
  EXPECT_EQ(p.name(), "rastrigin-shifted");
  // the optimum is away from the centre: f(centre) is not the minimum
  EXPECT_GT(p(p.bounds().centre()), 1.0);
}

TEST(BenchmarkFunctions, Cec2014) {
  for (int id : {1, 3, 5, 9}) {
    Problem p = make_benchmark_problem("cec2014-" + std::to_string(id), 30);
    EXPECT_DOUBLE_EQ(p.known_minimum, 100.0 * id);
    EXPECT_NEAR(p(cec2014_optimum(id, 30)), p.known_minimum, 1e-8) << id;
    EXPECT_GT(p(p.bounds().centre()), p.known_minimum);
  }
  test::expect_option_error([] { make_benchmark_problem("cec2014-3", 12); }, "dim");
  test::expect_option_error([] { make_benchmark_problem("cec2014-31", 10); }, "function");
  test::expect_option_error([] { make_benchmark_problem("himmelblau", 2); }, "function");
  test::expect_option_error([] { make_benchmark_problem("sphere", 0); }, "dim");
}

}  // namespace
}  // namespace fogcal::optim
