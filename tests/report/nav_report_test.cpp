#include "fogcal/report/nav_report.hpp"

#include <gtest/gtest.h>

#include "fogcal/sim/imu_simulator.hpp"
#include "fogcal/sim/trajectory.hpp"

namespace fogcal::report {
namespace {

TEST(NavReport, SummaryHasEveryKey) {
  TrajectorySpec spec = trajectory_preset("static24h");
  spec.segments[0].duration_s = 120.0;
  spec.rate_hz = 20.0;
  const ImuSimResult sim =
      simulate_imu(spec, ImuSimOptions::noise_free(Coefficients::paper_preset()));
  nav::NavigateOptions o;
  o.alignment.align_s = 60.0;
  const Coefficients c = Coefficients::paper_preset();
  const nlohmann::ordered_json j = navigate_json(nav::navigate(sim.imu, &c, o));
  for (const char* k : {"duration_s", "samples", "final_position_error_m", "max_position_error_m",
                        "final_north_error_m", "final_east_error_m", "wall_s"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  for (const char* k : {"roll_deg", "pitch_deg", "yaw_deg", "lat_est_deg", "method"}) {
    EXPECT_TRUE(j["alignment"].contains(k)) << k;
  }
  EXPECT_NEAR(j["initial_position"]["lat_deg"].get<double>(), 45.7, 1e-9);
}

}  // namespace
}  // namespace fogcal::report
