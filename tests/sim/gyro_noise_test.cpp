#include "fogcal/sim/gyro_noise.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"

namespace fogcal {
namespace {

// The message a bad datasheet figure gets: its own name and the value as given.
std::string datasheet_error(double arw, double bi, BiasModel model, double corr, double rrw) {
  try {
    (void)GyroNoiseOptions::datasheet(arw, bi, model, corr, rrw);
  } catch (const OptionError& e) {
    return e.what();
  }
  return {};
}

TEST(GyroNoise, DatasheetFiguresAreJudgedInTheirOwnUnits) {
  const GyroNoiseOptions n = GyroNoiseOptions::datasheet(0.002, 0.01, BiasModel::flicker);
  EXPECT_NEAR(n.arw_deg_rth(), 0.002, 1e-15);
  EXPECT_DOUBLE_EQ(n.bias_instability_dph(), 0.01);
  EXPECT_NO_THROW(n.validate());

  const std::string arw = datasheet_error(-1.0, 0.01, BiasModel::flicker, 100.0, 0.0);
  EXPECT_NE(arw.find("noise.arw_deg_rth"), std::string::npos) << arw;
  EXPECT_NE(arw.find("-1"), std::string::npos) << arw;  // what was given, not -60 deg/h/sqrt(Hz)
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(datasheet_error(0.001, nan, BiasModel::flicker, 100.0, 0.0)
                .find("noise.bias_instability_dph"),
            std::string::npos);
  EXPECT_NE(datasheet_error(0.001, 0.01, BiasModel::flicker, 100.0, -2.0).find("noise.rrw_dph_rth"),
            std::string::npos);
  // The correlation time counts only for the Gauss-Markov bias.
  EXPECT_NE(
      datasheet_error(0.001, 0.01, BiasModel::gauss_markov, 0.0, 0.0).find("noise.bias_corr_s"),
      std::string::npos);
  EXPECT_EQ(datasheet_error(0.001, 0.01, BiasModel::flicker, 0.0, 0.0), "");
}

}  // namespace
}  // namespace fogcal
