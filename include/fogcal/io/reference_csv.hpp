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

#include "fogcal/core/output_file.hpp"
#include "fogcal/io/trajectory_log.hpp"

namespace fogcal {

TrajectoryLog read_reference_csv(const std::filesystem::path& path);

/// Writes a reference CSV point by point (a navigation streams its solution through it);
/// atomic: nothing appears at `path` until commit().
class ReferenceCsvWriter {
 public:
  ReferenceCsvWriter(const std::filesystem::path& path, bool force, bool has_velocity,
                     bool has_attitude);
  void write(const TrajectoryPoint& p);
  void commit();

 private:
  AtomicOutputFile out_;
  bool velocity_;
  bool attitude_;
  std::string line_;
};

std::string reference_csv_text(const TrajectoryLog& log);
void write_reference_csv(const std::filesystem::path& path, const TrajectoryLog& log, bool force);

}  // namespace fogcal
