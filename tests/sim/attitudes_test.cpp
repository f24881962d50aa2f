#include "fogcal/sim/attitudes.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "fogcal/core/error.hpp"
#include "fogcal/geo/earth.hpp"
#include "fogcal/geo/units.hpp"

namespace fogcal {
namespace {

TEST(Attitudes, Cube24DistinctAndOrthonormal) {
  const auto atts = cube_attitudes_24();
  ASSERT_EQ(atts.size(), 24u);
  std::vector<Eigen::Matrix3d> dcms;
  for (const auto& a : atts) {
    const Eigen::Matrix3d c = dcm_from_attitude(a);
    EXPECT_LT((c * c.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(c.determinant(), 1.0, 1e-12);
    // A cube orientation: every entry is 0 or +-1.
    for (int i = 0; i < 9; ++i) {
      const double v = std::abs(c.data()[i]);
      EXPECT_TRUE(v < 1e-12 || std::abs(v - 1.0) < 1e-12);
    }
    dcms.push_back(c);
  }
  for (std::size_t i = 0; i < dcms.size(); ++i) {
    for (std::size_t j = i + 1; j < dcms.size(); ++j) EXPECT_GT((dcms[i] - dcms[j]).norm(), 0.5);
  }
  // Each body axis points up in exactly 4 attitudes.
  int up[6] = {};
  for (const auto& c : dcms) {
    for (int a = 0; a < 3; ++a) {
      if (c(2, a) > 0.5) ++up[2 * a];
      if (c(2, a) < -0.5) ++up[2 * a + 1];
    }
  }
  for (int u : up) EXPECT_EQ(u, 4);
}

TEST(Attitudes, SpecParsing) {
  EXPECT_EQ(attitudes_from_spec("24", 1).size(), 24u);
  EXPECT_EQ(attitudes_from_spec("12", 1).size(), 12u);
  EXPECT_EQ(attitudes_from_spec("random:30", 1).size(), 30u);
  EXPECT_EQ(attitudes_from_spec("random:30", 1), attitudes_from_spec("random:30", 1));
  EXPECT_NE(attitudes_from_spec("random:30", 1), attitudes_from_spec("random:30", 2));
  EXPECT_THROW(attitudes_from_spec("random:x", 1), OptionError);
  EXPECT_THROW(attitudes_from_spec("/no/such/file.csv", 1), InputError);
}

}  // namespace
}  // namespace fogcal
