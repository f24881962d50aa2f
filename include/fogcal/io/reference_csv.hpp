/// @file
/// Reference trajectory CSV (GNSS/DGPS positions, simulation truth, navigation output):
///
///   t_s,lat_deg,lon_deg,h_m[,ve_mps,vn_mps,vu_mps][,roll_deg,pitch_deg,yaw_deg]
///
/// `t` is accepted for `t_s`. Velocity is ENU, attitude in the PSINS Euler convention
/// (geo/attitude.hpp); both optional, all three columns or none. Times must strictly increase.
/// Errors name file:line. Degrees are converted to the library's radians here, once.
#pragma once

#include <filesystem>
#include <string>

#include "fogcal/io/trajectory_log.hpp"

namespace fogcal {

TrajectoryLog read_reference_csv(const std::filesystem::path& path);
std::string reference_csv_text(const TrajectoryLog& log);
void write_reference_csv(const std::filesystem::path& path, const TrajectoryLog& log, bool force);

}  // namespace fogcal
