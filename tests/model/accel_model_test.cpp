#include "fogcal/model/accel_model.hpp"

#include <random>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"

namespace fogcal {
namespace {

AccelCoefficients sample() {
  AccelCoefficients c = AccelCoefficients::ideal(1.0);
  c[Kax] = 1.0 + 120e-6;
  c[Kay] = 1.0 - 80e-6;
  c[Kaz] = 1.0 + 40e-6;
  c[axo] = 3e-4;
  c[ayo] = -2e-4;
  c[azo] = 5e-4;
  c[Eayx] = 2e-4;
  c[Eazx] = -1e-4;
  c[Eazy] = 3e-4;
  c[K2ax] = 2e-6;
  c[K2ay] = -1e-6;
  c[K2az] = 3e-6;
  return c;
}

TEST(AccelModel, ForwardByHandAndInverseRoundTrip) {
  const AccelCoefficients c = sample();
  const Eigen::Vector3d f(0.3, -1.2, 9.7);
  // By hand: g = E f with the unit lower-triangular E, N = K (g + K2 g^2 + a0).
  const Eigen::Vector3d g(f.x(), 2e-4 * f.x() + f.y(), -1e-4 * f.x() + 3e-4 * f.y() + f.z());
  const Eigen::Vector3d n = accel_output(c, f);
  for (int i = 0; i < 3; ++i) {
    const double expect = c[Kax + i] * (g[i] + c[K2ax + i] * g[i] * g[i] + c[axo + i]);
    EXPECT_NEAR(n[i], expect, 1e-14);
  }
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    EXPECT_LT((compensate_accel(c, accel_output(c, x)) - x).cwiseAbs().maxCoeff(), 1e-12);
  }
  // K2 = 0 exactly: the root stays continuous.
  AccelCoefficients lin = c;
  lin[K2ax] = lin[K2ay] = lin[K2az] = 0.0;
  EXPECT_LT((compensate_accel(lin, accel_output(lin, f)) - f).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(AccelModel, JsonIsStrictAndK2Optional) {
  const AccelCoefficients c = sample();
  const nlohmann::json j = c;
  EXPECT_EQ(j.get<AccelCoefficients>(), c);
  nlohmann::json nine = j;
  for (const char* k : {"K2ax", "K2ay", "K2az"}) nine.erase(k);
  EXPECT_EQ(accel_coefficients_from_json(nine, "t")[K2ax], 0.0);
  nlohmann::json bad = j;
  bad["Eaxy"] = 0.0;  // not a parameter of the lower-triangular frame
  EXPECT_THROW(accel_coefficients_from_json(bad, "t"), InputError);
  bad = j;
  bad.erase("Eazy");
  EXPECT_THROW(accel_coefficients_from_json(bad, "t"), InputError);
  bad = j;
  bad["Kay"] = 0.0;
  EXPECT_THROW(accel_coefficients_from_json(bad, "t"), InputError);
}

}  // namespace
}  // namespace fogcal
