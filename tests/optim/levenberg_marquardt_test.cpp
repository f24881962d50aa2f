// The generic Levenberg-Marquardt peer (Ceres).
#include <cstdint>
#include <memory>

#include <gtest/gtest.h>

#include "fogcal/optim/levenberg_marquardt.hpp"
#include "test_support.hpp"

namespace fogcal::optim {
namespace {

TEST(LevenbergMarquardt, SolvesALeastSquaresProblemWithinBounds) {
  // Rosenbrock as residuals (10 (x1 - x0^2), 1 - x0); minimum 0 at (1, 1). `calls` counts
  // every call of the objective and of the residuals, independently of the optimiser.
  auto calls = std::make_shared<std::int64_t>(0);
  Problem p(Bounds::uniform(2, -2, 2), [calls](const Eigen::VectorXd& x) {
    ++*calls;
    const double a = 10 * (x[1] - x[0] * x[0]), b = 1 - x[0];
    return a * a + b * b;
  });
  p.set_residuals(
      [calls](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        ++*calls;
        r[0] = 10 * (x[1] - x[0] * x[0]);
        r[1] = 1 - x[0];
      },
      2);
  LevenbergMarquardtOptions o;
  o.initial = Eigen::Vector2d(-1.2, 1.0);
  const OptimResult r = levenberg_marquardt(p, o);
  EXPECT_LT(r.best_f, 1e-16);
  EXPECT_NEAR(r.best_x[0], 1.0, 1e-7);
  EXPECT_LT(r.iterations, 100);
  EXPECT_EQ(r.evaluations, *calls);
  // a tight budget is never exceeded
  *calls = 0;
  o.stop.max_evaluations = 23;
  const OptimResult tight = levenberg_marquardt(p, o);
  EXPECT_LE(tight.evaluations, 23);
  EXPECT_LE(*calls, 23);
  EXPECT_EQ(tight.stop, StopReason::max_evaluations);
  test::expect_option_error(
      [&] { o.initial = Eigen::Vector3d(1, 2, 3), levenberg_marquardt(p, o); }, "initial");
  o.initial = Eigen::VectorXd();
  o.function_tolerance = -1;
  test::expect_option_error([&] { levenberg_marquardt(p, o); }, "function_tolerance");
}

}  // namespace
}  // namespace fogcal::optim
