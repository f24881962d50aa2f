// Position error series: exact summary statistics over every point, bounded memory.
#include "fogcal/nav/metrics.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "fogcal/geo/geodetic.hpp"

namespace fogcal::nav {
namespace {

TEST(Metrics, LongSeriesAreThinnedButTheStatisticsUseEveryPoint) {
  const Geodetic origin = Geodetic::from_degrees(45.0, 126.0, 0.0);
  PositionErrorSeries s;
  const int n = 100'003;  // a 28 h log at 1 s, not a power of two
  double max_h = 0.0, ss = 0.0, last = 0.0;
  for (int k = 0; k < n; ++k) {
    // A drift north that wiggles, so the maximum is not the last point.
    const double north_m = 1000.0 * std::sin(k * 1e-4) + 0.01 * k;
    const Geodetic p =
        Geodetic::from_degrees(45.0 + north_m / 6378137.0 * 180.0 / M_PI, 126.0, 0.0);
    s.add(static_cast<double>(k), origin, p);
    const double h = std::abs(north_m);
    max_h = std::max(max_h, h);
    ss += h * h;
    last = h;
  }
  const PositionErrors e = s.finish();
  EXPECT_LE(e.t_s.size(), PositionErrorSeries::kMaxPoints + 1);
  EXPECT_GE(e.t_s.size(), PositionErrorSeries::kMaxPoints / 2);
  EXPECT_EQ(e.t_s.front(), 0.0);
  EXPECT_EQ(e.t_s.back(), n - 1.0);  // the series ends with the last point
  EXPECT_TRUE(std::is_sorted(e.t_s.begin(), e.t_s.end()));
  EXPECT_NEAR(e.final_m, last, 1e-6 * last);
  EXPECT_NEAR(e.max_m, max_h, 1e-6 * max_h);
  EXPECT_NEAR(e.rms_m, std::sqrt(ss / n), 1e-6 * std::sqrt(ss / n));
  // Two series of the same length are thinned alike (index-aligned for Monte Carlo bands).
  PositionErrorSeries a, b;
  for (int k = 0; k < 40'000; ++k) {
    a.add(k, origin, origin);
    b.add(k, origin, origin);
  }
  EXPECT_EQ(a.finish().t_s, b.finish().t_s);
}

}  // namespace
}  // namespace fogcal::nav
