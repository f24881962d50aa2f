#include "fogcal/calib/residual_noise.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "calib_test_util.hpp"
#include "fogcal/core/error.hpp"

namespace fogcal::calib {
namespace {

TEST(ResidualNoise, WhiteNoiseIsDiagonalWithTheDwellVariance) {
  const StaticPositions data = testing::noise_free_positions();
  GyroNoiseOptions m = GyroNoiseOptions::datasheet(0.0005, 0.0);
  m.sf_jitter_ppm = 0.0;
  const ResidualNoise rn = residual_noise(data, Coefficients::paper_preset(), m);
  // A white rate density 60 ARW (deg/h)/sqrt(Hz) averaged over 300 s, seen through a unit
  // vector: (0.03)^2 / 300 on the diagonal, nothing off it.
  const double var = 0.03 * 0.03 / 300.0;
  for (int k = 0; k < data.size(); ++k) {
    EXPECT_NEAR(rn.covariance(k, k), var, 1e-12 * var);
    for (int l = 0; l < data.size(); ++l) {
      if (l != k) {
        EXPECT_NEAR(rn.covariance(k, l), 0.0, 1e-15 * var);
      }
    }
  }
  EXPECT_TRUE(rn.correlated);
  // L L^T = C.
  EXPECT_LT((rn.cholesky * rn.cholesky.transpose() - rn.covariance).cwiseAbs().maxCoeff(),
            1e-12 * var);
}

TEST(ResidualNoise, FlickerCorrelatesNeighbouringDwells) {
  const StaticPositions data = testing::noise_free_positions();
  GyroNoiseOptions m = GyroNoiseOptions::datasheet(0.0, 0.005);
  m.sf_jitter_ppm = 0.0;
  const ResidualNoise rn = residual_noise(data, Coefficients::paper_preset(), m);
  // Positions 0 and 1 (same face up, heading 0 and 90 deg): the z axis shares most of the
  // rate, so their residuals correlate through the common slow bias.
  const double rho = rn.covariance(0, 1) / std::sqrt(rn.covariance(0, 0) * rn.covariance(1, 1));
  EXPECT_GT(rho, 0.3) << rho;
  EXPECT_LT(rho, 1.0);
}

TEST(ResidualNoise, RepeatedDwellsDropTheCorrelation) {
  StaticPositions data = testing::noise_free_positions();
  const StaticPositions boot = data.select({0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
  const ResidualNoise rn = residual_noise(boot, Coefficients::paper_preset(), GyroNoiseOptions{});
  EXPECT_FALSE(rn.correlated);
  EXPECT_NEAR(rn.covariance(0, 1), 0.0, 1e-18);
  EXPECT_THROW(residual_noise(data, Coefficients::paper_preset(), GyroNoiseOptions::none()),
               InputError);
}

}  // namespace
}  // namespace fogcal::calib
