/// @file
/// The PSINS IMU logs (shared/data/README.md). Credit: PSINS toolbox, Gongmin Yan, NWPU,
/// BSD 2-clause.
///
/// Text (.imu): '%' comment lines, three header rows
///   1. pitch0 roll0 yaw0 (deg), VE0 VN0 VU0 (m/s)
///   2. lat0 (deg) lon0 (deg) h0 (m) t0 (s) sample interval (ms) g (m/s^2)
///   3. gyro scale (arcsec/count) x3, accelerometer scale (ug*s/count) x3
/// then one row per sample of integer counts gx gy gz ax ay az: angle increments (count x gyro
/// scale) and velocity increments (count x accel scale x 1e-6 x g), body Right-Forward-Up;
/// optionally a 7th column, the time (s) at the end of the sample (the first sample row decides
/// for the whole file). Without it the times are t0 + k dt and missing rows are invisible.
///
/// Binary (psins-bin32 / psins-bin64): records of 7 little-endian float32 / float64 values,
/// gyro increments (rad) x3, accelerometer increments (m/s) x3, time (s); no header, the
/// sample interval is the first time step. A file whose size is not a whole number of records
/// is refused (it is truncated or of the other width).
///
/// Both are read as streams (io/imu_reader.hpp): kind increment, gyro rad, accel m/s.
#pragma once

#include <filesystem>

#include "fogcal/io/imu_log.hpp"

namespace fogcal {

/// Reads a PSINS text log whole, as SI increments. InputError with file:line for a missing
/// header, a wrong field count, a non-numeric or non-finite field, or a non-positive interval.
ImuLog read_psins_imu(const std::filesystem::path& path);

/// Writes an ImuLog as PSINS text (counts rounded with the remainder carried to the next
/// sample; scales 0.1 arcsec and 125 ug*s). Atomic, refuses to overwrite without force.
void write_psins_imu(const std::filesystem::path& path, const ImuLog& log, bool force);

/// Writes an ImuLog as a PSINS binary log of float64 (value_bytes 8) or float32 (4) records.
void write_psins_binary(const std::filesystem::path& path, const ImuLog& log, int value_bytes,
                        bool force);

/// SI increments of a log in physical units (PSINS, increments text, rates in deg/h ...).
/// OptionError for raw `counts`, which need coefficients (nav::compensate_log).
ImuLog si_increments(const RawImuLog& log);

}  // namespace fogcal
