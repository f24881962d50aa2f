#include "fogcal/noise/noise_terms.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "fogcal/core/error.hpp"
#include "fogcal/noise/datasheet.hpp"

namespace fogcal::noise {
namespace {

TEST(AllanVariance, EachTermAgainstHandValues) {
  // IEEE 952 eq. C.1 term by term at tau = 2 s.
  NoiseTerms q;
  q.quantisation = 3.0;
  EXPECT_DOUBLE_EQ(allan_variance(q, 2.0), 3.0 * 9.0 / 4.0);  // 3Q^2/tau^2 = 6.75
  NoiseTerms n;
  n.white = 2.0;
  EXPECT_DOUBLE_EQ(allan_variance(n, 2.0), 2.0);  // N^2/tau
  NoiseTerms b;
  b.flicker = 1.0;
  EXPECT_NEAR(allan_variance(b, 2.0), 2.0 * std::numbers::ln2 / std::numbers::pi, 1e-15);
  EXPECT_NEAR(std::sqrt(allan_variance(b, 123.0)), 0.6643, 1e-4);  // the 0.664 B floor
  NoiseTerms k;
  k.random_walk = 3.0;
  EXPECT_DOUBLE_EQ(allan_variance(k, 2.0), 6.0);  // K^2 tau/3
  NoiseTerms r;
  r.ramp = 0.5;
  EXPECT_DOUBLE_EQ(allan_variance(r, 2.0), 0.5);  // R^2 tau^2/2
  NoiseTerms all = q;
  all.white = n.white;
  all.flicker = b.flicker;
  all.random_walk = k.random_walk;
  all.ramp = r.ramp;
  EXPECT_NEAR(allan_variance(all, 2.0),
              6.75 + 2.0 + 2.0 * std::numbers::ln2 / std::numbers::pi + 6.0 + 0.5, 1e-14);
}

TEST(AllanVariance, GaussMarkovTermAdds) {
  NoiseTerms t;
  t.gauss_markov = {2.0, 10.0};
  // T = tau: (sigma^2)(2 - 3 + 4/e - 1/e^2)
  const double expect = 4.0 * (-1.0 + 4.0 * std::exp(-1.0) - std::exp(-2.0));
  EXPECT_NEAR(allan_variance(t, 10.0), expect, 1e-13);
}

TEST(AllanVariance, ReadOffsOfIeee952) {
  // N = sigma(1 h) * sqrt(1 h) on the -1/2 line; K = sigma(3 s) on the +1/2 line (tau in s).
  NoiseTerms n;
  n.white = 0.03;
  EXPECT_NEAR(std::sqrt(allan_variance(n, 3600.0)) * 60.0, 0.03, 1e-15);
  NoiseTerms k;
  k.random_walk = 0.2;
  EXPECT_NEAR(std::sqrt(allan_variance(k, 3.0)), 0.2, 1e-15);
}

TEST(NoiseUnits, GyroConversionsAndRoundTrips) {
  using namespace datasheet;
  EXPECT_DOUBLE_EQ(white_from_arw_deg_rth(0.0005), 0.03);  // (deg/h) sqrt(s)
  EXPECT_DOUBLE_EQ(random_walk_from_rrw_dph_rth(0.6), 0.01);
  EXPECT_DOUBLE_EQ(quantisation_from_arcsec(2.5), 2.5);
  EXPECT_DOUBLE_EQ(ramp_from_dph_per_h(7.2), 0.002);
  for (double v : {1e-6, 0.0005, 0.37, 12.0}) {
    EXPECT_NEAR(arw_deg_rth_from_white(white_from_arw_deg_rth(v)), v, 1e-15 * v);
    EXPECT_NEAR(rrw_dph_rth_from_random_walk(random_walk_from_rrw_dph_rth(v)), v, 1e-15 * v);
    EXPECT_NEAR(arcsec_from_quantisation(quantisation_from_arcsec(v)), v, 1e-15 * v);
    EXPECT_NEAR(dph_per_h_from_ramp(ramp_from_dph_per_h(v)), v, 1e-15 * v);
  }
  // ARW from first principles: a 1 h mean of white rate noise N scatters as N/sqrt(3600 s);
  // integrated over 1 h the angle (deg) scatters as that times 1 h, i.e. ARW * sqrt(1 h).
  const double arw = 0.0005;
  const double N = white_from_arw_deg_rth(arw);
  EXPECT_NEAR(N / std::sqrt(3600.0) * 1.0, arw, 1e-15);
}

TEST(NoiseUnits, AccelConversionsAndRoundTrips) {
  using namespace datasheet;
  EXPECT_NEAR(white_from_vrw_ug_rthz(50.0), 50.0 * 9.80665e-6, 1e-18);
  EXPECT_NEAR(accel_from_ug(20.0), 1.96133e-4, 1e-18);
  for (double v : {0.1, 25.0, 1e4}) {
    EXPECT_NEAR(vrw_ug_rthz_from_white(white_from_vrw_ug_rthz(v)), v, 1e-14 * v);
    EXPECT_NEAR(ug_from_accel(accel_from_ug(v)), v, 1e-14 * v);
  }
}

TEST(NoiseTerms, ValidateNamesTheField) {
  NoiseTerms t;
  EXPECT_NO_THROW(t.validate("gyro.gx"));
  EXPECT_TRUE(t.is_zero());
  t.white = -1.0;
  try {
    t.validate("gyro.gx");
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("gyro.gx.white"), std::string::npos) << e.what();
  }
  t.white = 0.0;
  t.flicker = std::nan("");
  EXPECT_THROW(t.validate("x"), OptionError);
  t.flicker = 0.0;
  t.gauss_markov = {1.0, 0.0};
  try {
    t.validate("g");
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_NE(std::string(e.what()).find("g.gauss_markov.tau_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace fogcal::noise
