/// @file
/// fogcal's IMU CSV (docs/navigation.md "Formats"): a raw IMU log, body frame Right-Forward-Up,
/// in the units the sensor gives, so that the same log can be re-navigated with any gyro
/// coefficient set. Layout:
///
///   # fogcal-imu version=1 kind=rate gyro_unit=counts accel_unit=m/s^2 dt_s=0.01 lat_deg=45.7 ...
///   t_s,gx,gy,gz,ax,ay,az
///   0.01,9731.25,...
///
/// The first line is mandatory and carries key=value pairs:
///   kind        rate (each row is the mean over its sample interval) | increment (the integral)
///   gyro_unit   counts (raw FOG output: rate = N, increment = N*T; needs coefficients)
///               | deg/h | deg/s | rad/s (rate) | rad (increment)
///   accel_unit  m/s^2 | g (rate) | m/s (increment)
///   dt_s        nominal sample interval, s (> 0)
///   optional    lat_deg lon_deg h_m (initial position), roll_deg pitch_deg yaw_deg (initial
///               attitude, PSINS Euler convention), ve_mps vn_mps vu_mps (initial velocity)
/// The names of fogcal 0.1 (output, dph, rad_s, mps2, mps) are still read. Further '#' lines are
/// comments. `t_s` is the end of each sample interval; it must increase by dt_s (+-50 %): a gap,
/// a repeated or decreasing stamp, a short row, a non-finite field is an InputError naming
/// file:line. Read as a stream (io/imu_reader.hpp); `read_imu_csv` reads it whole.
#pragma once

#include <filesystem>
#include <functional>

#include "fogcal/io/imu_log.hpp"

namespace fogcal {

/// Reads a whole IMU CSV.
RawImuLog read_imu_csv(const std::filesystem::path& path);
/// True when the file starts with the `# fogcal-imu` line.
bool is_imu_csv(const std::filesystem::path& path);
/// Writes an IMU CSV, streamed (24 h at 100 Hz is ~1 GB) to a temporary file renamed into
/// place at the end; refuses to overwrite without `force`. 12 significant digits. Progress:
/// the fraction of the rows written.
void write_imu_csv(const std::filesystem::path& path, const RawImuLog& log, bool force,
                   const std::function<void(double)>& progress = {});

/// An SI increment log (e.g. from a PSINS file) as a raw log: kind increment, gyro rad,
/// accel m/s; header information carried over.
RawImuLog raw_from_imu_log(const ImuLog& log);

}  // namespace fogcal
