/// @file
/// fogcal's IMU CSV (docs/navigation.md "Formats"): a raw IMU log, body frame Right-Forward-Up,
/// in the units the sensor gives, so that the same log can be re-navigated with any gyro
/// coefficient set. Layout:
///
///   # fogcal-imu version=1 kind=rate gyro_unit=output accel_unit=mps2 dt_s=0.01 lat_deg=45.7 ...
///   t_s,gx,gy,gz,ax,ay,az
///   0.01,9731.25,...
///
/// The first line is mandatory and carries key=value pairs:
///   kind        rate (each row is the mean over its sample interval) | increment (the integral)
///   gyro_unit   output (raw FOG output: rate = N, increment = N*T counts; needs coefficients)
///               | dph | rad_s (rate) | rad (increment)
///   accel_unit  mps2 (rate) | mps (increment)
///   dt_s        nominal sample interval, s (> 0)
///   optional    lat_deg lon_deg h_m (initial position), roll_deg pitch_deg yaw_deg (initial
///               attitude, PSINS Euler convention), ve_mps vn_mps vu_mps (initial velocity)
/// Further '#' lines are comments. `t_s` is the end of each sample interval; it must increase by
/// dt_s (+-50 %): a gap, a repeated or decreasing stamp, a short row, a non-finite field is an
/// InputError naming file:line.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fogcal/io/imu_log.hpp"
#include "fogcal/model/static_positions.hpp"

namespace fogcal {

enum class ImuKind { rate, increment };
enum class GyroUnit { output, dph, rad_s, rad };
enum class AccelUnit { mps2, mps };

std::string_view to_string(ImuKind k);
std::string_view to_string(GyroUnit u);
std::string_view to_string(AccelUnit u);

/// A raw IMU log as stored in the IMU CSV.
struct RawImuLog {
  ImuKind kind = ImuKind::rate;
  GyroUnit gyro_unit = GyroUnit::output;
  AccelUnit accel_unit = AccelUnit::mps2;
  double dt_s = 0.0;
  std::vector<double> t_s;  ///< end of each sample interval, s
  Eigen::Matrix3Xd gyro;    ///< column k = sample k, in gyro_unit
  Eigen::Matrix3Xd accel;   ///< column k = sample k, in accel_unit
  std::string source;
  std::optional<Geodetic> pos0;             ///< initial position
  std::optional<Attitude> att0;             ///< attitude at the start of the log
  std::optional<Eigen::Vector3d> vel0_enu;  ///< m/s

  std::size_t size() const { return t_s.size(); }
  /// Throws InputError (naming `source`) for an invalid kind/unit pair, dt_s <= 0 or
  /// mismatched column counts.
  void validate() const;
};

/// Reads an IMU CSV (see the file comment).
RawImuLog read_imu_csv(const std::filesystem::path& path);
/// True when the file starts with the `# fogcal-imu` line.
bool is_imu_csv(const std::filesystem::path& path);
/// Writes an IMU CSV, streamed (24 h at 100 Hz is ~1 GB) to a temporary file renamed into
/// place at the end; refuses to overwrite without `force`. 12 significant digits.
void write_imu_csv(const std::filesystem::path& path, const RawImuLog& log, bool force);

/// An SI increment log (e.g. from a PSINS file) as a raw log: kind increment, gyro rad,
/// accel m/s; header information carried over.
RawImuLog raw_from_imu_log(const ImuLog& log);

}  // namespace fogcal
